#include "peer_setup.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace vigil::bench {
namespace {

double EnvNumber(const char* name, double fallback) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::atof(value) : fallback;
}

std::string EnvString(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return value != nullptr ? value : fallback;
}

}  // namespace

GeneratorOptions PeerGeneratorOptions(int agents, int steps) {
  GeneratorOptions o;
  o.agents = agents;
  o.steps = steps;
  o.seed = 2026;
  o.zones = false;
  o.waypoints = false;
  o.meetings = true;
  return o;
}

double PeerCpuLimit(int agents, int steps) {
  const double agent_steps = static_cast<double>(agents) * steps;
  const double limit = agent_steps <= 120     ? 60.0
                       : agent_steps <= 1000  ? 120.0
                       : agent_steps <= 10000 ? 300.0
                                              : 600.0;
  return EnvNumber("VIGIL_IPOPT_MAX_CPU_TIME", limit);
}

void SetPeerIpoptOptions(double smallest_radius, double cpu_limit,
                         Ipopt::OptionsList* options) {
  options->SetStringValue("hessian_approximation", "limited-memory");
  options->SetStringValue("mu_strategy",
                          EnvString("VIGIL_IPOPT_MU_STRATEGY", "monotone"));
  // |p - p'|^2 - r^2 <= delta means |p - p'| - r <= delta / (2 r) metres.
  // Linear rows are in metres; no quadratic rows (radius infinite): 1 m.
  const bool usable = smallest_radius > 0 && std::isfinite(smallest_radius);
  const double constr_viol_tol =
      (usable ? std::min(smallest_radius, 1.0) : 1.0) * kPeerFeasibility;
  options->SetNumericValue("constr_viol_tol", constr_viol_tol);
  options->SetNumericValue("acceptable_constr_viol_tol", constr_viol_tol);
  options->SetNumericValue("tol", EnvNumber("VIGIL_IPOPT_TOL", 1e-6));
  options->SetNumericValue("max_cpu_time", cpu_limit);
  options->SetIntegerValue("max_iter", 1000000);  // the time cap rules
  options->SetIntegerValue(
      "print_level", static_cast<int>(EnvNumber("VIGIL_IPOPT_PRINT_LEVEL", 0)));
  options->SetStringValue("sb", "yes");  // no banner
}

}  // namespace vigil::bench

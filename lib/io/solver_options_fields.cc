#include "io/solver_options_fields.h"

#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "vigil/scenario.h"

namespace vigil::internal {
namespace {

using Member = std::variant<double SolverOptions::*, int SolverOptions::*,
                            bool SolverOptions::*>;

// The initial repair's former key, still read as initial_repair.
constexpr char kDeprecatedInitialRepair[] = "route_around_zones";

struct Field {
  const char* name;
  Member member;
};

// Every tunable field; log and callbacks are not data.
const std::vector<Field>& Fields() {
  static const std::vector<Field> fields = {
      {"max_iterations", &SolverOptions::max_iterations},
      {"time_limit_seconds", &SolverOptions::time_limit_seconds},
      {"max_inner_iterations", &SolverOptions::max_inner_iterations},
      {"proximal_weight", &SolverOptions::proximal_weight},
      {"initial_repair", &SolverOptions::initial_repair},
      {kDeprecatedInitialRepair, &SolverOptions::initial_repair},
      {"initial_rho", &SolverOptions::initial_rho},
      {"adaptive_rho", &SolverOptions::adaptive_rho},
      {"residual_balancing", &SolverOptions::residual_balancing},
      {"rho_mu", &SolverOptions::rho_mu},
      {"rho_tau", &SolverOptions::rho_tau},
      {"min_rho", &SolverOptions::min_rho},
      {"max_rho", &SolverOptions::max_rho},
      {"per_constraint_rho", &SolverOptions::per_constraint_rho},
      {"rho_update_interval", &SolverOptions::rho_update_interval},
      {"primal_tolerance_abs", &SolverOptions::primal_tolerance_abs},
      {"primal_tolerance_rel", &SolverOptions::primal_tolerance_rel},
      {"dual_tolerance_abs", &SolverOptions::dual_tolerance_abs},
      {"dual_tolerance_rel", &SolverOptions::dual_tolerance_rel},
      {"feasibility_tolerance", &SolverOptions::feasibility_tolerance},
      {"acceptable_residual_factor",
       &SolverOptions::acceptable_residual_factor},
      {"acceptable_iterations", &SolverOptions::acceptable_iterations},
      {"polish", &SolverOptions::polish},
      {"polish_margin", &SolverOptions::polish_margin},
      {"max_polish_iterations", &SolverOptions::max_polish_iterations},
      {"initial_penalty_factor", &SolverOptions::initial_penalty_factor},
      {"initial_inner_tolerance", &SolverOptions::initial_inner_tolerance},
      {"inner_tolerance_shrink", &SolverOptions::inner_tolerance_shrink},
      {"penalty_growth", &SolverOptions::penalty_growth},
      {"infeasibility_decrease", &SolverOptions::infeasibility_decrease},
      {"multiplier_bound", &SolverOptions::multiplier_bound},
      {"max_outer_inner_iterations",
       &SolverOptions::max_outer_inner_iterations},
      {"divergence_factor", &SolverOptions::divergence_factor},
      {"divergence_iterations", &SolverOptions::divergence_iterations},
      {"presolve", &SolverOptions::presolve},
      {"detect_infeasibility", &SolverOptions::detect_infeasibility},
      {"infeasibility_window", &SolverOptions::infeasibility_window},
      {"infeasibility_threshold", &SolverOptions::infeasibility_threshold},
      {"initial_damping", &SolverOptions::initial_damping},
      {"max_damping_retries", &SolverOptions::max_damping_retries},
      {"quasi_newton_memory", &SolverOptions::quasi_newton_memory},
      {"ball_tangential_curvature", &SolverOptions::ball_tangential_curvature},
      {"max_inner_evaluations", &SolverOptions::max_inner_evaluations},
      {"max_memory_bytes", &SolverOptions::max_memory_bytes},
      {"num_threads", &SolverOptions::num_threads},
  };
  return fields;
}

}  // namespace

void ReadSolverOptions(const YamlField& solver, SolverOptions* options) {
  solver.ExpectMap();
  std::vector<std::string> names;
  for (const Field& f : Fields()) names.push_back(f.name);
  names.push_back("method");
  solver.CheckKeys(names);
  if (const YamlField method = solver["method"]; method.exists()) {
    const std::string name = method.String();
    if (name == ToString(SolverMethod::kAdmm)) {
      options->method = SolverMethod::kAdmm;
    } else if (name == ToString(SolverMethod::kAugmentedLagrangian)) {
      options->method = SolverMethod::kAugmentedLagrangian;
    } else {
      method.Fail("expected admm or augmented_lagrangian, got '" + name + "'");
    }
  }
  if (solver[kDeprecatedInitialRepair].exists() &&
      solver["initial_repair"].exists()) {
    solver[kDeprecatedInitialRepair].Fail(
        "a deprecated name of initial_repair, which is given too: give one");
  }
  for (const Field& f : Fields()) {
    const YamlField value = solver[f.name];
    if (!value.exists()) continue;
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(options->*member)>;
          if constexpr (std::is_same_v<T, double>) {
            options->*member = value.Number();
          } else if constexpr (std::is_same_v<T, int>) {
            options->*member = value.Integer();
          } else {
            options->*member = value.Boolean();
          }
        },
        f.member);
  }
  if (options->num_threads > kMaxThreads) {
    solver["num_threads"].Fail("expected at most " +
                               std::to_string(kMaxThreads) + " threads");
  }
  const std::string invalid = options->Validate();
  if (!invalid.empty()) solver.FailAtNamedChild(invalid);
}

}  // namespace vigil::internal

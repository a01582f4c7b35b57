#include "solver/admm_carry.h"

#include <string>
#include <utility>

#include "vigil/solver.h"

namespace vigil::internal {
namespace {

// The fields that others read from a state (Solver).
constexpr char kIterate[] = "iterate";
constexpr char kIteration[] = "iteration";
constexpr char kStartingRho[] = "starting_rho";

const std::vector<double>* Find(const Carry& carry, const char* name) {
  const auto found = carry.find(std::string(AdmmCarry::kPrefix) + name);
  return found == carry.end() ? nullptr : &found->second;
}

}  // namespace

bool AdmmCarry::safeguarded() const {
  return method == static_cast<int>(SolverMethod::kAugmentedLagrangian);
}

template <class Self, class Visitor>
void AdmmCarry::VisitFields(Self& self, Visitor& v) {
  v.Field("method", self.method);
  v.Field(kIteration, self.iteration);
  v.Field(kIterate, self.iterate);
  v.Field("acceptable_count", self.acceptable_count);
  v.Field("last_polish_iteration", self.last_polish_iteration);
  v.Field("polish_failed", self.polish_failed);
  v.Field(kStartingRho, self.starting_rho);
  v.Field("damping", self.damping);
  v.Field("objective_gradient_norm", self.objective_gradient_norm);
  v.Field("penalty_gradient_norm", self.penalty_gradient_norm);
  v.Field("penalty/previous_primal", self.previous_primal);
  v.Field("penalty/previous_total_primal", self.previous_total_primal);
  const long long n = self.iteration;
  v.Field("history/objective", self.objective_history, n);
  v.Field("history/primal", self.primal_history, n);
  v.Field("history/dual", self.dual_history, n);
  v.Field("history/rho", self.rho_history, n);
  v.Field("history/violation", self.violation_history, n);
  if (!self.safeguarded()) return;
  v.Field("gradient_scale", self.gradient_scale);
  v.Field("length_scale", self.length_scale);
  v.Field("previous_objective", self.previous_objective);
  v.Field("previous_infeasibility", self.previous_infeasibility);
}

void AdmmCarry::Save(CarryWriter out) const { VisitFields(*this, out); }

bool AdmmCarry::Restore(CarryReader in) {
  AdmmCarry read;
  VisitFields(read, in);
  if (!in.ok()) return false;
  *this = std::move(read);
  return true;
}

const std::vector<double>* CarriedIterate(const Carry& carry) {
  return Find(carry, kIterate);
}

int CarriedIteration(const Carry& carry) {
  const std::vector<double>* iteration = Find(carry, kIteration);
  return iteration != nullptr && iteration->size() == 1
             ? static_cast<int>((*iteration)[0])
             : -1;
}

double CarriedStartingRho(const Carry& carry) {
  const std::vector<double>* rho = Find(carry, kStartingRho);
  return rho != nullptr && rho->size() == 1 ? (*rho)[0] : 0.0;
}

}  // namespace vigil::internal

#include "solver/iterate_guard.h"

#include <algorithm>
#include <cmath>

namespace vigil::internal {

void IterateGuard::Start(const Trajectory& q, double objective,
                         double violation, double length) {
  bound_ = factor_ * std::max(violation, length);
  above_ = 0;
  best_feasible_iteration_ = -1;
  least_violation_ = violation;
  least_violated_ = q;
  if (violation <= tolerance_) {
    best_feasible_iteration_ = 0;
    best_objective_ = objective;
    best_feasible_ = q;
  }
}

bool IterateGuard::Record(int k, const Trajectory& q, double objective,
                          double violation) {
  if (!std::isfinite(violation) || !std::isfinite(objective)) return false;
  if (violation < least_violation_) {
    least_violation_ = violation;
    least_violated_ = q;
  }
  if (violation <= tolerance_ &&
      (!has_feasible() || objective < best_objective_)) {
    best_feasible_iteration_ = k;
    best_objective_ = objective;
    best_feasible_ = q;
  }
  if (factor_ <= 0.0) return false;
  above_ = violation > bound_ ? above_ + 1 : 0;
  return above_ >= iterations_;
}

}  // namespace vigil::internal

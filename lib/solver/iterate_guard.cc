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

void IterateGuard::Save(CarryWriter out) const {
  out.Put("bound", bound_);
  out.Put("above", above_);
  out.Put("best_feasible_iteration", best_feasible_iteration_);
  out.Put("best_objective", best_objective_);
  out.Put("least_violation", least_violation_);
  if (has_feasible()) out.PutVector("best_feasible", best_feasible_.data());
  out.PutVector("least_violated", least_violated_.data());
}

bool IterateGuard::Restore(CarryReader in, const Trajectory& shape) {
  IterateGuard g = *this;
  in.Get("bound", &g.bound_);
  in.Get("above", &g.above_);
  in.Get("best_feasible_iteration", &g.best_feasible_iteration_);
  in.Get("best_objective", &g.best_objective_);
  in.Get("least_violation", &g.least_violation_);
  const long long size = static_cast<long long>(shape.data().size());
  std::vector<double> best, least;
  if (g.has_feasible()) in.GetVector("best_feasible", &best, size);
  in.GetVector("least_violated", &least, size);
  if (!in.ok()) return false;
  g.best_feasible_ = g.least_violated_ = shape;
  if (g.has_feasible()) g.best_feasible_.data() = std::move(best);
  g.least_violated_.data() = std::move(least);
  *this = std::move(g);
  return true;
}

}  // namespace vigil::internal

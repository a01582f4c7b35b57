#include "solver/iterate_guard.h"

#include <algorithm>
#include <cmath>
#include <utility>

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
  } else {
    best_feasible_ = Trajectory();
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

template <class Self, class Visitor>
void IterateGuard::VisitFields(Self& self, Visitor& v) {
  v.Field("bound", self.bound_);
  v.Field("above", self.above_);
  v.Field("best_feasible_iteration", self.best_feasible_iteration_);
  v.Field("best_objective", self.best_objective_);
  v.Field("least_violation", self.least_violation_);
  if (self.has_feasible()) v.Field("best_feasible", self.best_feasible_);
  v.Field("least_violated", self.least_violated_);
}

void IterateGuard::Save(CarryWriter out) const { VisitFields(*this, out); }

// The trajectories take `shape` first, so that the reader requires
// positions of its size.
bool IterateGuard::Restore(CarryReader in, const Trajectory& shape) {
  IterateGuard g = *this;
  g.best_feasible_ = g.least_violated_ = shape;
  VisitFields(g, in);
  if (!in.ok()) return false;
  if (!g.has_feasible()) g.best_feasible_ = Trajectory();
  *this = std::move(g);
  return true;
}

}  // namespace vigil::internal

// What the solve keeps of its iterates besides the current one: the best
// verified-feasible iterate (by objective) and the least violated one, and
// the divergence test.
//
// Divergence: the verifier's worst violation v_k exceeds
//   bound = factor * max(v_0, L)
// (v_0 the initial guess's worst violation, L the agents' mean travel
// bound) for `iterations` consecutive iterations.  A feasible problem's
// iterates start at v_0 and approach its feasible set; iterates that stay
// ten travel bounds and ten initial violations away are leaving the
// problem, not solving it.
#ifndef VIGIL_SOLVER_ITERATE_GUARD_H_
#define VIGIL_SOLVER_ITERATE_GUARD_H_

#include "solver/state_carry.h"
#include "vigil/trajectory.h"

namespace vigil::internal {

class IterateGuard {
 public:
  // factor 0 disables the divergence test.
  IterateGuard(double factor, int iterations, double feasibility_tolerance)
      : factor_(factor),
        iterations_(iterations),
        tolerance_(feasibility_tolerance) {}

  // The initial guess: its worst violation and the length scale L.
  void Start(const Trajectory& q, double objective, double violation,
             double length);
  // Records iterate k; returns true when divergence is established.
  bool Record(int k, const Trajectory& q, double objective, double violation);

  bool has_feasible() const { return best_feasible_iteration_ >= 0; }
  int best_feasible_iteration() const { return best_feasible_iteration_; }
  double best_feasible_objective() const { return best_objective_; }
  const Trajectory& best_feasible() const { return best_feasible_; }
  // The least violated iterate (the initial guess included).
  const Trajectory& least_violated() const { return least_violated_; }
  double least_violation() const { return least_violation_; }
  double bound() const { return bound_; }

  // Everything Start() set and Record() updated, for a warm start; Restore
  // returns false (and changes nothing) when `in` lacks it or its
  // trajectories do not have the shape of `shape`.
  void Save(CarryWriter out) const;
  bool Restore(CarryReader in, const Trajectory& shape);

  // Equal settings and kept quantities: a restored guard equals the one
  // saved.
  bool operator==(const IterateGuard&) const = default;

 private:
  // The carried fields, listed once for Save and Restore (state_carry.h).
  template <class Self, class Visitor>
  static void VisitFields(Self& self, Visitor& v);

  double factor_;
  int iterations_;
  double tolerance_;
  double bound_ = 0.0;
  int above_ = 0;  // consecutive iterations above bound_
  int best_feasible_iteration_ = -1;
  double best_objective_ = 0.0;
  double least_violation_ = 0.0;
  Trajectory best_feasible_, least_violated_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_ITERATE_GUARD_H_

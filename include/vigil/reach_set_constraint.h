// Secure by construction: keep the reach set of an unobserved interval
// clear of protected zones.
//
// For one agent observed (by schedule) at steps t1 < t2, a robot with travel
// bound v can reach unseen the set E = {x : |x - q(t1)| + |x - q(t2)| <=
// v (t2 - t1)}.  E misses a zone (grown by `margin`) iff the shortest path
// from q(t1) to q(t2) through the zone is at least v (t2 - t1).  The
// constraint has one term per zone,
//   D_k(q) = ShortestDetourThrough(zone_k grown by margin, q(t1), q(t2))
//   Z_k    = [v (t2 - t1), +infinity),
// projected by max(v (t2 - t1), .).  Its Jacobian (envelope theorem: the
// gradient of a minimum over a fixed set is the gradient at the minimiser
// x*) is that of |x* - q(t1)| + |x* - q(t2)| with x* held fixed, or of
// |q(t1) - q(t2)| when the segment meets the zone.  Formulas and the
// exactness argument: docs/reach-sets.md.
#ifndef VIGIL_REACH_SET_CONSTRAINT_H_
#define VIGIL_REACH_SET_CONSTRAINT_H_

#include <string>
#include <vector>

#include "vigil/audit.h"
#include "vigil/constraint.h"
#include "vigil/geometry.h"
#include "vigil/problem.h"

namespace vigil {

class ReachSetConstraint
    : public internal::BuiltinConstraint<SeparableConstraint, ReachSetSpec> {
 public:
  // `max_step` is the agent's travel bound v.  Throws std::invalid_argument
  // when ReachSetSpec::Validate() fails, and ProblemError unless every zone
  // has dimension `dimension` (2 or 3).  Zones that are empty (after
  // growing) cannot be reached and get no term; params().zones keeps them.
  ReachSetConstraint(std::string name, int dimension, int agent, int step_from,
                     int step_to, double max_step,
                     std::vector<ProtectedZone> zones, double margin = 0.0);

  std::string type() const override { return "reach"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void ProjectTerm(int t, const double* v, double* z) const override;

  int agent() const { return params().agent; }
  int step_from() const { return params().step_from; }
  int step_to() const { return params().step_to; }
  double max_step() const { return params().max_step; }
  double margin() const { return params().margin; }
  // v (t2 - t1): the path length a robot can cover unseen.
  double budget() const { return max_step() * (step_to() - step_from()); }
  // The zones that have terms (term k reads zones()[k]), as given, and
  // grown by the margin (what D measures against).
  const std::vector<ProtectedZone>& zones() const { return zones_; }
  const std::vector<ConvexZone>& grown_zones() const { return grown_; }

 private:
  std::vector<ProtectedZone> zones_;
  std::vector<ConvexZone> grown_;
};

// Adds a ReachSetConstraint for `agent` between scheduled observations at
// steps t1 < t2, with v = problem->max_step(agent).  Throws ProblemError on
// an unknown agent, steps outside 0..T, or the constructor's conditions.
ReachSetConstraint& AddReachSetConstraint(
    Problem* problem, const std::string& name, int agent, int step_from,
    int step_to, const std::vector<ProtectedZone>& zones, double margin = 0.0);

// Scheduled observations: the steps at which `problem`'s constraints
// guarantee that each agent is observed in every plan the solver accepts,
// whatever the plan: 0 and T when they are checkpoints, and the step t of
// every meeting with a one-step window [t, t] whose distance plus
// `tolerance` (the solver's feasibility tolerance) is at most
// observation.distance (for both of its agents).  A meeting with a wider
// window does not count: which of its steps observes is the solver's
// choice.  Leaving out an observation only merges gaps, and the reach set
// of a merged gap contains those of its parts (triangle inequality), so
// keeping the merged gaps clear is conservative.  Per agent, ascending,
// without repeats.
std::vector<std::vector<int>> ScheduledObservations(
    const Problem& problem, const ObservationModel& observation,
    double tolerance);

// Adds a ReachSetConstraint named "<prefix>/<agent name>/<t1>-<t2>" for
// every gap (t1, t2) between consecutive scheduled observations of every
// agent that has no reach set of that name on that gap yet (a repeated
// call adds nothing), against `zones`; returns the constraints added (in
// agent, then step order).  Throws ProblemError when another constraint
// (a meeting, a reach set of another gap) holds the name: skipping it would
// leave the gap unguarded.  Gaps before the first
// or after the last scheduled observation (start or goal not a checkpoint)
// are open and not covered.  Throws ProblemError for an invalid margin or
// zone dimension.
std::vector<ReachSetConstraint*> AddScheduledReachSets(
    Problem* problem, const ObservationModel& observation,
    const std::vector<ProtectedZone>& zones, double margin, double tolerance,
    const std::string& prefix);

}  // namespace vigil

#endif  // VIGIL_REACH_SET_CONSTRAINT_H_

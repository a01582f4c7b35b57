// Security audit: can a hijacked robot reach a protected zone unseen?
//
// An agent counts as observed at step t when another agent is within
// `ObservationModel::distance` of it in the plan (and at its start and goal
// when those are checkpoints).  Between consecutive observations (t1, p1)
// and (t2, p2) a robot with travel bound v per step can be anywhere in the
// reach set  E = {x : |x - p1| + |x - p2| <= v (t2 - t1)}  (an ellipse in
// 2-D, a prolate spheroid in 3-D) without being seen.  The plan is secure
// when no such set meets a protected zone.  Before an agent's first
// observation (when its start is not a checkpoint) and after its last (goal
// not a checkpoint) the gap is open: the reach set is the ball of radius
// v t around the one observed position.  Formulas and the exactness
// argument: docs/reach-sets.md; the CLI and files: docs/security.md.
#ifndef VIGIL_AUDIT_H_
#define VIGIL_AUDIT_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "vigil/geometry.h"
#include "vigil/problem.h"
#include "vigil/trajectory.h"

namespace vigil {

// When an agent counts as observed.
struct ObservationModel {
  double distance = 0.0;          // another agent within this (m)
  bool start_checkpoint = false;  // observed at step 0
  bool goal_checkpoint = false;   // observed at step T
};

// The shortest path length from `p1` to `p2` through the closed zone:
// min over x in closure(zone) of |x - p1| + |x - p2|, and the minimiser.
// Exact (no sampling) for 2-D polygons and 3-D polytopes, bounded or not;
// +infinity for an empty zone.  The reach set with budget L meets the open
// zone iff length < L (for a zone with an interior; a degenerate zone, e.g.
// two opposite half-spaces, is measured by its closure).  Throws
// std::invalid_argument when p1 or p2 has another dimension than the zone
// or is not finite.
struct ZoneDetour {
  double length = 0.0;
  Eigen::VectorXd point;  // a minimiser (empty for an empty zone)
};
ZoneDetour ShortestDetourThrough(const ConvexZone& zone,
                                 const Eigen::VectorXd& p1,
                                 const Eigen::VectorXd& p2);

// One unobserved interval of one agent that reaches a protected zone.
struct AuditBreach {
  int agent = -1;
  int step_from = 0;  // last observation before the gap (t1); -1 if open
  int step_to = 0;    // next observation (t2); -1 if open
  std::string zone;   // the protected zone reached
  // Budget minus the shortest detour through the zone: v (t2 - t1) -
  // ShortestDetourThrough(zone, p1, p2).length (m of path, > 0 in a breach);
  // for an open gap, budget minus the distance from the observed position
  // to the zone.
  double depth = 0.0;
};

struct AuditReport {
  bool secure = true;
  // Per agent (trajectory order): the steps at which it is observed.
  std::vector<std::vector<int>> observed_steps;
  // Every (gap, protected zone) pair whose reach set meets the zone, deepest
  // first.
  std::vector<AuditBreach> breaches;
  // Agents with no observation at all while protected zones exist: their
  // whole mission is unseen (reported as insecure, not as a breach).
  std::vector<int> never_observed;
  // The (gap, protected zone) pair of greatest depth, breach or not: in a
  // secure plan depth <= 0 and -depth is the path length to spare (how close
  // the plan comes to insecure).  Unset without gaps or protected zones.
  std::optional<AuditBreach> closest;

  // One line: "secure" or "insecure: N gaps reach protected zones; worst
  // agent a steps t1-t2 reaches zone Z by depth d m" (open gaps read "before
  // step t2" / "after step t1"), followed by "; K agents never observed
  // (names)" when there are such agents.
  std::string BriefReport(const Problem& problem) const;
  // Observation steps per agent and every breach, as a table.
  std::string FullReport(const Problem& problem) const;
};

// Audits `q` (a trajectory of `problem`); v = problem.max_step(agent).
// Observed means another agent within distance (<=) at the same step.
// Every pair of consecutive observations is a gap, one step apart included
// (the robot moves between steps too).  Throws ProblemError when q's shape
// does not match, q has a non-finite position, ObservationModel::distance
// is not finite and positive, or a zone's dimension differs from the
// problem's.
AuditReport AuditPlan(const Problem& problem, const Trajectory& q,
                      const ObservationModel& observation,
                      const std::vector<ProtectedZone>& zones);

}  // namespace vigil

#endif  // VIGIL_AUDIT_H_

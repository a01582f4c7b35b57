// Presolve: which members of each union constraint can be satisfied at all.
//
// A meeting ("agents a and b within d at some step of the window") and a
// waypoint ("some agent passes within r of p on some segment of the
// window") are unions of per-term sets.  ADMM projects onto the member that
// is closest now, and a local method cannot switch members against that
// pull.  When the closest member is out of reach of the travel bounds from
// the fixed starts (and goals), ADMM is trapped in an infeasible member
// (paper test 3).  Before iterating, the presolve therefore marks every term
// that no trajectory obeying the travel bounds can satisfy; the solver's
// union projections (ADMM rows and polishing) choose among the others only.
//
// The tests are necessary conditions (distances between fixed points
// against the farthest the agents can travel), so no term of a feasible
// trajectory is ever excluded.  Only the travel bounds are used; zones,
// keep-in bounds and separation may make a kept term infeasible too.
//
//   meeting at step j:  |s_a - s_b| <= j (v_a + v_b) + d, and, when both
//     goals are fixed, |g_a - g_b| <= (T - j)(v_a + v_b) + d;
//   waypoint term of agent a reading steps j_lo..j_hi (a segment j..j+1 or
//     a single position j): |p - s_a| <= j_hi v_a + r, and, with a goal,
//     |p - g_a| <= (T - j_lo) v_a + r.  Every point of a segment is within
//     (j+1) v_a of s_a and (T - j) v_a of g_a (the weaker endpoint bound).
//
// A constraint with no reachable term makes the problem infeasible.
#ifndef VIGIL_SOLVER_REACHABILITY_H_
#define VIGIL_SOLVER_REACHABILITY_H_

#include <string>
#include <vector>

#include "vigil/problem.h"

namespace vigil::internal {

// Per-term flags (1 = reachable) of a MeetingConstraint or
// WaypointConstraint of `problem`; empty for any other constraint (nothing
// is known, every term stays).  A bound is failed only when exceeded by
// more than `slack` metres, so rounding never excludes a term.
std::vector<unsigned char> ReachableTerms(const Problem& problem,
                                          const Constraint& constraint,
                                          double slack);

// The part s in [lo, hi] of a segment q_j + s (q_{j+1} - q_j) that the
// travel bounds can bring within a waypoint's radius (see
// ReachableSegmentPart in reachability.cc: every point of the segment is
// within (j + s) v of the start and (T - j - s) v of the goal).
struct SegmentPart {
  double lo = 0.0, hi = 1.0;
  bool reachable() const { return lo <= hi; }
  bool partial() const { return lo > 0.0 || hi < 1.0; }
};

// Per term of a WaypointConstraint on segments (not broad phase), the
// reachable part of its segment; empty for any other constraint.
std::vector<SegmentPart> ReachableSegmentParts(const Problem& problem,
                                               const Constraint& constraint,
                                               double slack);

// A constraint none of whose terms is reachable.
struct UnreachableConstraint {
  int constraint = 0;
  std::string message;  // "<name>: no step of window 33..37 is ..."
};

// The presolve's result for every constraint of a problem.
class Reachability {
 public:
  Reachability() = default;  // nothing excluded
  Reachability(const Problem& problem, double slack);

  // Whether term t of constraint c may be chosen by its union projection.
  bool admissible(int c, int t) const;
  // Whether some term of constraint c is excluded (and another kept).
  bool restricted(int c) const;
  int num_excluded_terms() const { return num_excluded_; }
  const std::vector<UnreachableConstraint>& unreachable() const {
    return unreachable_;
  }
  // What the presolve found for constraint c ("meet13 keeps steps 33..35
  // of window 33..37 ..." or the unreachable message); empty when nothing
  // was excluded.
  const std::string& note(int c) const;

  // Restricts each reachable waypoint segment term to its reachable part
  // (WaypointConstraint::RestrictSegment), so that the term's distance and
  // its pull act on the part a feasible trajectory can use: a segment
  // whose near end is out of reach otherwise pulls that end, against the
  // travel bounds.  No feasible trajectory is lost.  RestoreSegments
  // measures whole segments again.
  void RestrictSegments(Problem* problem) const;
  void RestoreSegments(Problem* problem) const;

  // z <- the projection of v (constraint c's rows) onto the union of its
  // admissible members; excluded terms keep their value.  scratch holds
  // num_rows() doubles.  v and z may alias.  Excluded terms are moved out
  // of reach of the built-in projections, which move only the member
  // nearest its set; constraints of other types are never restricted.
  void Project(const Constraint& constraint, int c, const double* v, double* z,
               double* scratch) const;

 private:
  std::vector<std::vector<unsigned char>> admissible_;  // per constraint
  std::vector<unsigned char> restricted_;
  std::vector<UnreachableConstraint> unreachable_;
  std::vector<std::string> notes_;  // per constraint
  int num_excluded_ = 0;
  struct PartialSegment {
    int constraint = 0, term = 0;
    SegmentPart part;
  };
  std::vector<PartialSegment> partial_segments_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_REACHABILITY_H_

// Where to add a meeting that splits an agent's unobserved gap: the
// candidate steps, a reachability test and the choice of the observer.
#ifndef VIGIL_SECURE_MEETING_CHOICE_H_
#define VIGIL_SECURE_MEETING_CHOICE_H_

#include <functional>
#include <optional>
#include <vector>

#include "secure/free_space.h"
#include "vigil/constraints.h"
#include "vigil/problem.h"
#include "vigil/trajectory.h"

namespace vigil::internal {

// A gap of one agent between observations at `from` and `to` (-1 = open
// end: before the first or after the last observation; both -1 = never
// observed).
struct Gap {
  int agent = -1;
  int from = -1, to = -1;
};

// The steps at which a new observation splits the gap usefully, and the
// steps a meeting window may cover (strictly inside a closed gap).
struct GapSteps {
  StepWindow candidates;  // empty when first > last
  StepWindow allowed;
};
// Closed gap: the middle half of (from, to).  Open at the start: the first
// half of [0, to); open at the end: the second half of (from, T]; never
// observed: the middle half of [0, T].
GapSteps CandidateSteps(const Gap& gap, int horizon);

// What the reachability test knows of a problem: the zone-avoiding path
// lengths and, per agent, the sources at its start and goal (computed when
// first needed).
class MeetingReach {
 public:
  explicit MeetingReach(const Problem& problem);
  // x can be agent's position at step t: outside every zone, with paths
  // from its start and to its goal within its travel bound.
  bool Reachable(int agent, int t, const FreeSpace::Point& x) const;

 private:
  const FreeSpace::Source& SourceAt(int agent, bool goal) const;

  const Problem& problem_;
  FreeSpace space_;
  // [2 agent] = start, [2 agent + 1] = goal.
  mutable std::vector<std::optional<FreeSpace::Source>> sources_;
};

// Sufficient test that agents a and b can be within `distance` of each
// other at step t, given their starts, goals, travel bounds and forbidden
// zones: each moves from its position in q towards the other's along the
// segment between them, as far as its reachable set at step t (the points
// within v t of its start and v (T - t) of its goal along paths that avoid
// the zones) allows.  Without zones the largest such move is exact (balls
// around start and goal); with zones it is searched among 8 fractions of
// that move, and it is sufficient for the positions, not for the segments
// between steps (a step across a bend of the shortest path can cut the
// zone's corner).
bool CanMeetAt(const Problem& problem, const Trajectory& q, int a, int b, int t,
               double distance);
bool CanMeetAt(const MeetingReach& reach, const Problem& problem,
               const Trajectory& q, int a, int b, int t, double distance);

struct MeetingChoice {
  int observer = -1;
  int step = 0;
  StepWindow window;
  double current_distance = 0.0;  // |q_a(t) - q_b(t)| in q
  int split_cost = 0;             // split_cost(step); 0 when not given
};
// How many of the two pieces a split of the gap at step t leaves insecure
// (0, 1 or 2): the choice's first criterion, when given.
using SplitCost = std::function<int(int t)>;

// The observer and step that minimise, over the candidate steps, first
// `split_cost` (when set), then the current distance to the gap's agent,
// among those CanMeetAt accepts; ties go to the step nearest the middle of
// the candidates.  Unset when none.  `reach` must be of `problem` (its
// zones, starts and goals); build it once for all the gaps of a round: its
// visibility graph costs O(V^3).
std::optional<MeetingChoice> ChooseMeeting(const MeetingReach& reach,
                                           const Problem& problem,
                                           const Trajectory& q, const Gap& gap,
                                           double distance,
                                           int window_half_width,
                                           const SplitCost& split_cost = {});
std::optional<MeetingChoice> ChooseMeeting(const Problem& problem,
                                           const Trajectory& q, const Gap& gap,
                                           double distance,
                                           int window_half_width);

}  // namespace vigil::internal

#endif  // VIGIL_SECURE_MEETING_CHOICE_H_

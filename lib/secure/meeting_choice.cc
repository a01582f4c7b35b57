// Choosing the meeting that splits a gap (see meeting_choice.h).
#include "secure/meeting_choice.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vigil::internal {
namespace {

// A 2-D or 3-D point without heap storage (the search runs per candidate
// step and observer).
using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 3, 1>;

Vec At(const Trajectory& q, int agent, int t) {
  return Eigen::Map<const Eigen::VectorXd>(q.at(agent, t), q.dimension());
}

// Largest alpha in [0, 1] such that p + s d stays in the ball (c, r) for
// every s in [0, alpha] (p is in the ball, up to the solver's tolerance).
double ReachAlong(const Vec& p, const Vec& d, const Eigen::VectorXd& c,
                  double r) {
  const double a = d.squaredNorm();
  if (a == 0.0) return 1.0;
  const Vec w = p - c;
  const double b = w.dot(d);
  const double disc = b * b - a * (w.squaredNorm() - r * r);
  if (disc <= 0.0) return 0.0;
  return std::clamp((-b + std::sqrt(disc)) / a, 0.0, 1.0);
}

// How far (fraction of the segment p -> p + d) agent `agent` can move
// along it at step t within its reachable set.
double ReachFraction(const Problem& problem, int agent, int t, const Vec& p,
                     const Vec& d) {
  const Agent& info = problem.agent(agent);
  const double v = problem.max_step(agent);
  double alpha = ReachAlong(p, d, info.start, v * t);
  if (info.goal) {
    alpha = std::min(alpha,
                     ReachAlong(p, d, *info.goal, v * (problem.horizon() - t)));
  }
  return alpha;
}

// The largest of the fractions alpha * k / 8 (k = 8..1) of the move
// p -> p + d at which `agent` can be at step t; 0 (where the plan has it)
// when none.
double FreeFraction(const MeetingReach& reach, int agent, int t, const Vec& p,
                    const Vec& d, double alpha) {
  constexpr int kSteps = 8;
  for (int k = kSteps; k >= 1; --k) {
    const double f = alpha * k / kSteps;
    const Vec x = p + f * d;
    if (reach.Reachable(agent, t, x)) return f;
  }
  return 0.0;
}

StepWindow Clamp(StepWindow w, StepWindow to) {
  return {std::max(w.first, to.first), std::min(w.last, to.last)};
}

}  // namespace

GapSteps CandidateSteps(const Gap& gap, int horizon) {
  const int T = horizon;
  if (gap.from >= 0 && gap.to >= 0) {
    const int length = gap.to - gap.from, quarter = length / 4;
    const StepWindow allowed{gap.from + 1, gap.to - 1};
    return {Clamp({gap.from + quarter, gap.to - quarter}, allowed), allowed};
  }
  if (gap.to >= 0) {  // open at the start
    const StepWindow allowed{0, gap.to - 1};
    return {{0, std::max(0, (gap.to - 1) / 2)}, allowed};
  }
  if (gap.from >= 0) {  // open at the end
    const int count = T - gap.from;
    return {{T - (count - 1) / 2, T}, {gap.from + 1, T}};
  }
  return {{T / 4, T - T / 4}, {0, T}};
}

MeetingReach::MeetingReach(const Problem& problem)
    : problem_(problem),
      space_(problem),
      sources_(2 * static_cast<size_t>(problem.num_agents())) {}

const FreeSpace::Source& MeetingReach::SourceAt(int agent, bool goal) const {
  std::optional<FreeSpace::Source>& source = sources_[2 * agent + goal];
  if (!source) {
    const Agent& info = problem_.agent(agent);
    source = space_.From(goal ? *info.goal : info.start);
  }
  return *source;
}

bool MeetingReach::Reachable(int agent, int t,
                             const FreeSpace::Point& x) const {
  // Rounding slack: the ball test above admits its boundary.
  const double v = problem_.max_step(agent), slack = 1e-9 * (1.0 + v * t);
  if (!(space_.Distance(SourceAt(agent, false), x) <= v * t + slack)) {
    return false;
  }
  return !problem_.agent(agent).goal ||
         space_.Distance(SourceAt(agent, true), x) <=
             v * (problem_.horizon() - t) + slack;
}

bool CanMeetAt(const MeetingReach& reach, const Problem& problem,
               const Trajectory& q, int a, int b, int t, double distance) {
  const Vec pa = At(q, a, t), pb = At(q, b, t);
  const Vec d = pb - pa;
  const double gap = d.norm();
  if (gap <= distance) return true;
  // Travel bounds alone first (exact along the segment, cheap); the
  // zone-aware search only for pairs that pass.
  const double alpha = ReachFraction(problem, a, t, pa, d);
  const double beta = ReachFraction(problem, b, t, pb, -d);
  if ((1.0 - alpha - beta) * gap > distance) return false;
  const double alpha_free = FreeFraction(reach, a, t, pa, d, alpha);
  const double beta_free = FreeFraction(reach, b, t, pb, -d, beta);
  return std::max(0.0, 1.0 - alpha_free - beta_free) * gap <= distance;
}

bool CanMeetAt(const Problem& problem, const Trajectory& q, int a, int b, int t,
               double distance) {
  return CanMeetAt(MeetingReach(problem), problem, q, a, b, t, distance);
}

std::optional<MeetingChoice> ChooseMeeting(const MeetingReach& reach,
                                           const Problem& problem,
                                           const Trajectory& q, const Gap& gap,
                                           double distance,
                                           int window_half_width,
                                           const SplitCost& split_cost) {
  GapSteps steps = CandidateSteps(gap, problem.horizon());
  steps.candidates = Clamp(steps.candidates, steps.allowed);
  if (steps.candidates.first > steps.candidates.last) return std::nullopt;
  const double middle = 0.5 * (steps.candidates.first + steps.candidates.last);
  std::optional<MeetingChoice> best;
  double best_offset = std::numeric_limits<double>::infinity();
  for (int t = steps.candidates.first; t <= steps.candidates.last; ++t) {
    const int cost = split_cost ? split_cost(t) : 0;
    if (best && cost > best->split_cost) continue;
    for (int b = 0; b < problem.num_agents(); ++b) {
      if (b == gap.agent) continue;
      const double now = (At(q, gap.agent, t) - At(q, b, t)).norm();
      const double offset = std::abs(t - middle);
      // Distances equal up to rounding (parallel lanes) are ties.
      const double tie = 1e-9 * (1.0 + now);
      if (best && cost == best->split_cost &&
          (now > best->current_distance + tie ||
           (now >= best->current_distance - tie && offset >= best_offset))) {
        continue;  // no better than the best: skip the reachability test
      }
      if (!CanMeetAt(reach, problem, q, gap.agent, b, t, distance)) continue;
      best = MeetingChoice{
          b, t,
          Clamp({t - window_half_width, t + window_half_width}, steps.allowed),
          now, cost};
      best_offset = offset;
    }
  }
  return best;
}

std::optional<MeetingChoice> ChooseMeeting(const Problem& problem,
                                           const Trajectory& q, const Gap& gap,
                                           double distance,
                                           int window_half_width) {
  return ChooseMeeting(MeetingReach(problem), problem, q, gap, distance,
                       window_half_width);
}

}  // namespace vigil::internal

// Choosing the meeting that splits a gap (see meeting_choice.h).
#include "secure/meeting_choice.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vigil::internal {
namespace {

// Largest alpha in [0, 1] such that p + s d stays in the ball (c, r) for
// every s in [0, alpha] (p is in the ball, up to the solver's tolerance).
double ReachAlong(const Eigen::VectorXd& p, const Eigen::VectorXd& d,
                  const Eigen::VectorXd& c, double r) {
  const double a = d.squaredNorm();
  if (a == 0.0) return 1.0;
  const Eigen::VectorXd w = p - c;
  const double b = w.dot(d);
  const double disc = b * b - a * (w.squaredNorm() - r * r);
  if (disc <= 0.0) return 0.0;
  return std::clamp((-b + std::sqrt(disc)) / a, 0.0, 1.0);
}

// How far (fraction of the segment p -> p + d) agent `agent` can move
// along it at step t within its reachable set.
double ReachFraction(const Problem& problem, int agent, int t,
                     const Eigen::VectorXd& p, const Eigen::VectorXd& d) {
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
double FreeFraction(const MeetingReach& reach, int agent, int t,
                    const Eigen::VectorXd& p, const Eigen::VectorXd& d,
                    double alpha) {
  constexpr int kSteps = 8;
  for (int k = kSteps; k >= 1; --k) {
    const double f = alpha * k / kSteps;
    if (reach.Reachable(agent, t, p + f * d)) return f;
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
    : problem_(problem), space_(problem) {
  for (const Agent& agent : problem.agents()) {
    starts_.push_back(space_.From(agent.start));
    goals_.push_back(agent.goal ? std::optional(space_.From(*agent.goal))
                                : std::nullopt);
  }
}

bool MeetingReach::Reachable(int agent, int t, const Eigen::VectorXd& x) const {
  // Rounding slack: the ball test above admits its boundary.
  const double v = problem_.max_step(agent), slack = 1e-9 * (1.0 + v * t);
  if (!(space_.Distance(starts_[agent], x) <= v * t + slack)) return false;
  const auto& goal = goals_[agent];
  return !goal ||
         space_.Distance(*goal, x) <= v * (problem_.horizon() - t) + slack;
}

bool CanMeetAt(const MeetingReach& reach, const Problem& problem,
               const Trajectory& q, int a, int b, int t, double distance) {
  const Eigen::VectorXd pa = q.position(a, t), pb = q.position(b, t);
  const Eigen::VectorXd d = pb - pa;
  const double gap = d.norm();
  if (gap <= distance) return true;
  const double alpha =
      FreeFraction(reach, a, t, pa, d, ReachFraction(problem, a, t, pa, d));
  const double beta =
      FreeFraction(reach, b, t, pb, -d, ReachFraction(problem, b, t, pb, -d));
  return std::max(0.0, 1.0 - alpha - beta) * gap <= distance;
}

bool CanMeetAt(const Problem& problem, const Trajectory& q, int a, int b, int t,
               double distance) {
  return CanMeetAt(MeetingReach(problem), problem, q, a, b, t, distance);
}

std::optional<MeetingChoice> ChooseMeeting(const Problem& problem,
                                           const Trajectory& q, const Gap& gap,
                                           double distance,
                                           int window_half_width) {
  GapSteps steps = CandidateSteps(gap, problem.horizon());
  steps.candidates = Clamp(steps.candidates, steps.allowed);
  if (steps.candidates.first > steps.candidates.last) return std::nullopt;
  const double middle = 0.5 * (steps.candidates.first + steps.candidates.last);
  const MeetingReach reach(problem);
  std::optional<MeetingChoice> best;
  double best_offset = std::numeric_limits<double>::infinity();
  for (int t = steps.candidates.first; t <= steps.candidates.last; ++t) {
    for (int b = 0; b < problem.num_agents(); ++b) {
      if (b == gap.agent ||
          !CanMeetAt(reach, problem, q, gap.agent, b, t, distance)) {
        continue;
      }
      const double now = (q.position(gap.agent, t) - q.position(b, t)).norm();
      const double offset = std::abs(t - middle);
      // Distances equal up to rounding (parallel lanes) are ties.
      const double tie = 1e-9 * (1.0 + now);
      if (best &&
          (now > best->current_distance + tie ||
           (now >= best->current_distance - tie && offset >= best_offset))) {
        continue;
      }
      best = MeetingChoice{
          b, t,
          Clamp({t - window_half_width, t + window_half_width}, steps.allowed),
          now};
      best_offset = offset;
    }
  }
  return best;
}

}  // namespace vigil::internal

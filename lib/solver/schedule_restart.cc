#include "solver/schedule_restart.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "constraints/builtin_kind.h"
#include "solver/admm.h"
#include "solver/admm_carry.h"

namespace vigil::internal {
namespace {

using Pins = std::map<int, Eigen::VectorXd>;  // step -> position

// The agent's path through its pins, linear between consecutive ones and
// held at the last one after it (a free end).
void Interpolate(const Pins& pins, int agent, Trajectory* q) {
  const auto& [last, held] = *pins.rbegin();
  for (int j = last + 1; j <= q->horizon(); ++j) q->position(agent, j) = held;
  for (auto next = std::next(pins.begin()); next != pins.end(); ++next) {
    const auto& [a, pa] = *std::prev(next);
    const auto& [b, pb] = *next;
    for (int j = a; j <= b; ++j) {
      const double s = static_cast<double>(j - a) / (b - a);
      q->position(agent, j) = (1.0 - s) * pa + s * pb;
    }
  }
}

class ScheduleBuilder {
 public:
  ScheduleBuilder(const Problem& problem, const Trajectory& guess)
      : problem_(problem), q_(guess), pins_(problem.num_agents()) {
    const int horizon = problem.horizon();
    for (int a = 0; a < problem.num_agents(); ++a) {
      pins_[a][0] = q_.position(a, 0);
      if (problem.agent(a).goal) pins_[a][horizon] = q_.position(a, horizon);
    }
  }

  void PinWaypoint(const WaypointConstraint& w) {
    int best_agent = -1;
    double best = std::numeric_limits<double>::infinity();
    for (int a : w.agents()) {
      for (int j = w.window().first; j <= w.window().last; ++j) {
        const double d = (q_.position(a, j) - w.point()).norm();
        if (d < best) best = d, best_agent = a;
      }
    }
    if (best_agent < 0) return;
    const int j = WaypointStep(w, best_agent);
    if (!pins_[best_agent].count(j)) Pin(best_agent, j, w.point());
  }

  void PinMeeting(const MeetingConstraint& m) {
    const int a = m.agent_a(), b = m.agent_b();
    int step = m.window().first;
    double gap = std::numeric_limits<double>::infinity();
    for (int j = m.window().first; j <= m.window().last; ++j) {
      const double d = (q_.position(a, j) - q_.position(b, j)).norm();
      if (d < gap) gap = d, step = j;
    }
    const bool pinned_a = pins_[a].count(step) > 0;
    const bool pinned_b = pins_[b].count(step) > 0;
    if (pinned_a && pinned_b) return;
    const Eigen::VectorXd pa = q_.position(a, step), pb = q_.position(b, step);
    const Eigen::VectorXd mid = 0.5 * (pa + pb);
    // Half the final distance along b -> a (min(d, gap) apart).
    const double scale =
        gap > 0.0 ? 0.5 * std::min(m.distance(), gap) / gap : 0.0;
    const Eigen::VectorXd half = (pa - pb) * scale;
    if (pinned_a) {
      Pin(b, step, pa - 2.0 * half);
    } else if (pinned_b) {
      Pin(a, step, pb + 2.0 * half);
    } else {
      Pin(a, step, mid + half);
      Pin(b, step, mid - half);
    }
  }

  Trajectory Finish() {
    problem_.ApplyFixedPositions(&q_);
    return q_;
  }

 private:
  // The window's step nearest the constant-speed step to the point and on
  // to the goal; for a free end, the first step the travel bound reaches
  // the point's radius at (the middle of the window when unbounded).
  int WaypointStep(const WaypointConstraint& w, int agent) const {
    const int horizon = problem_.horizon();
    const StepWindow window = w.window();
    const double from = (w.point() - q_.position(agent, 0)).norm();
    const double v = problem_.max_step(agent);
    double ideal = 0.5 * (window.first + window.last);
    if (problem_.agent(agent).goal) {
      const double to = (w.point() - q_.position(agent, horizon)).norm();
      if (from + to > 0.0) ideal = horizon * from / (from + to);
    } else if (std::isfinite(v) && v > 0.0) {
      ideal = std::ceil(std::max(0.0, from - w.radius()) / v);
    }
    return std::clamp(static_cast<int>(std::lround(ideal)), window.first,
                      window.last);
  }

  void Pin(int agent, int step, const Eigen::VectorXd& position) {
    if (problem_.IsFixed(agent, step)) return;
    pins_[agent][step] = position;
    Interpolate(pins_[agent], agent, &q_);
  }

  const Problem& problem_;
  Trajectory q_;
  std::vector<Pins> pins_;
};

}  // namespace

Trajectory ScheduleStart(const Problem& problem, const Trajectory& guess) {
  ScheduleBuilder builder(problem, guess);
  for (int c = 0; c < problem.num_constraints(); ++c) {
    if (const auto* w = KindIf<WaypointSpec>(problem.constraint(c))) {
      builder.PinWaypoint(*w);
    }
  }
  for (int c = 0; c < problem.num_constraints(); ++c) {
    if (const auto* m = KindIf<MeetingSpec>(problem.constraint(c))) {
      builder.PinMeeting(*m);
    }
  }
  return builder.Finish();
}

bool ChecksVerdictFromSchedule(const SolverSummary& summary, bool warm) {
  return !warm && summary.status == SolverStatus::kInfeasible &&
         summary.iterations > 0;
}

bool OverrulesVerdict(const SolverSummary& second,
                      const SolverOptions& options) {
  return second.status != SolverStatus::kInvalidInput &&
         second.status != SolverStatus::kNumericalFailure &&
         second.worst_violation <= options.feasibility_tolerance;
}

namespace {

constexpr char kChainGuess[] = "schedule/guess";

}  // namespace

bool ChainOf(const SolverState& state, const Trajectory& shape,
             ScheduleChain* chain) {
  const auto guess = state.carry.find(kChainGuess);
  const int before = CarriedIteration(state.carry);
  if (guess == state.carry.end() || before < 0 ||
      guess->second.size() != shape.data().size()) {
    return false;
  }
  chain->guess = shape;
  chain->guess.data() = guess->second;
  chain->iterations_before = before;
  return true;
}

void KeepChain(const Trajectory& guess, SolverState* state) {
  state->carry[kChainGuess] = guess.data();
}

bool CheckVerdictFromSchedule(const SolverOptions& options,
                              std::chrono::steady_clock::time_point began,
                              Problem* problem, const Trajectory& guess,
                              const std::vector<int>& appended_from,
                              SymbolicCache* cache, Trajectory* trajectory,
                              SolverSummary* summary, SolverState* state) {
  Trajectory start = ScheduleStart(*problem, guess);
  SolverOptions second_options = options;
  // What is left of the limit now: the first solve's own clock misses the
  // caller's work before it (the memory estimate, the set-up's analyses).
  const std::chrono::duration<double> spent =
      std::chrono::steady_clock::now() - began;
  second_options.time_limit_seconds -= spent.count();
  if (start.data() == guess.data() ||
      !(second_options.time_limit_seconds > 0.0)) {
    return false;  // no second start, or no time left for it
  }
  SolverSummary second;
  SolverState second_state;
  Admm admm(second_options, problem, &start, &second, &second_state, cache);
  admm.set_appended_from(appended_from);
  admm.Run();
  admm.RecordPhaseTimes();
  const double first_seconds = summary->total_seconds;
  const int first_iterations = summary->iterations;
  if (OverrulesVerdict(second, options)) {
    second.message +=
        "; from the schedule start, after a local "
        "infeasibility verdict at iteration " +
        std::to_string(first_iterations) + " from the guess";
    second.total_seconds += first_seconds;
    *summary = std::move(second);
    *trajectory = std::move(start);
    *state = std::move(second_state);
    return true;
  }
  summary->message += "; confirmed from the schedule start (" +
                      std::to_string(second.iterations) +
                      " iterations, worst violation " +
                      std::to_string(second.worst_violation) + " m)";
  summary->total_seconds += second.total_seconds;
  return false;
}

}  // namespace vigil::internal

#include "solver/stop_condition.h"

#include <utility>

namespace vigil::internal {
namespace {

StopCondition::PollHook& Hook() {
  static StopCondition::PollHook hook;
  return hook;
}

}  // namespace

const char* ToString(SolvePhase phase) {
  switch (phase) {
    case SolvePhase::kSetUp:
      return "the set-up";
    case SolvePhase::kInitialRepair:
      return "the initial repair";
    case SolvePhase::kTerms:
      return "the constraints' terms for the start";
    case SolvePhase::kStructure:
      return "the structure and its analysis";
    case SolvePhase::kStart:
      return "the start's evaluation";
    case SolvePhase::kIterations:
      return "the iterations";
  }
  return "the solve";
}

StopCondition::StopCondition(Clock::time_point start, double time_limit_seconds,
                             const std::atomic<bool>* flag)
    : start_(start), limit_(time_limit_seconds), flag_(flag) {}

void StopCondition::SetPollHook(PollHook hook) { Hook() = std::move(hook); }

double StopCondition::elapsed_seconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

// The message says where the solve stopped when that was before its
// iterations: the plan is then the start (partly repaired).
void StopCondition::Stop(StopReason reason, const std::string& what) {
  reason_ = reason;
  message_ = what;
  if (phase_ != SolvePhase::kIterations) {
    message_.append(" during ").append(ToString(phase_));
  }
}

StopReason StopCondition::Check() {
  if (reason_ != StopReason::kNone) return reason_;
  if ((Hook() && Hook()(phase_)) ||
      (flag_ != nullptr && flag_->load(std::memory_order_relaxed))) {
    Stop(StopReason::kUserStop, "a stop was requested");
  } else if (elapsed_seconds() >= limit_ - reserve_) {
    Stop(StopReason::kTimeLimit, "reached time_limit_seconds");
  }
  return reason_;
}

bool StopCondition::WouldOverrun(double seconds, const std::string& work) {
  if (Check() != StopReason::kNone) return true;
  if (!(elapsed_seconds() + seconds > limit_ - reserve_)) return false;
  Stop(StopReason::kTimeLimit, work + " would end past time_limit_seconds");
  return true;
}

std::function<bool()> StopPredicate(StopCondition* stop) {
  if (stop == nullptr) return {};
  return [stop] { return stop->Check() != StopReason::kNone; };
}

}  // namespace vigil::internal

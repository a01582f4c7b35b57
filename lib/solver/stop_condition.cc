#include "solver/stop_condition.h"

namespace vigil::internal {

StopCondition::StopCondition(Clock::time_point start, double time_limit_seconds,
                             const std::atomic<bool>* flag)
    : start_(start), limit_(time_limit_seconds), flag_(flag) {}

double StopCondition::elapsed_seconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

StopReason StopCondition::Check() {
  if (reason_ != StopReason::kNone) return reason_;
  if (flag_ != nullptr && flag_->load(std::memory_order_relaxed)) {
    reason_ = StopReason::kUserStop;
    message_ = "a stop was requested";
  } else if (elapsed_seconds() >= limit_ - reserve_) {
    reason_ = StopReason::kTimeLimit;
    message_ = "reached time_limit_seconds";
  }
  return reason_;
}

bool StopCondition::WouldOverrun(double seconds, const std::string& work) {
  if (Check() != StopReason::kNone) return true;
  if (!(elapsed_seconds() + seconds > limit_ - reserve_)) return false;
  reason_ = StopReason::kTimeLimit;
  message_ = work + " would end past time_limit_seconds";
  return true;
}

}  // namespace vigil::internal

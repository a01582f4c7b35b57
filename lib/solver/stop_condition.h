// When a solve must end early: its time limit, or a stop flag that a signal
// handler or another thread sets.  Checked by the outer loop between
// iterations and by the q-step and polishing between trial points and
// factorisations, so that a stop waits for at most one of those.
#ifndef VIGIL_SOLVER_STOP_CONDITION_H_
#define VIGIL_SOLVER_STOP_CONDITION_H_

#include <atomic>
#include <chrono>
#include <string>

namespace vigil::internal {

enum class StopReason { kNone, kTimeLimit, kUserStop };

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  // flag may be null (no asynchronous stop); time_limit_seconds may be
  // infinite.
  StopCondition(Clock::time_point start, double time_limit_seconds,
                const std::atomic<bool>* flag);

  // Seconds kept back from the limit for ending the solve (the final
  // verification and objective): the checks below fire that much earlier,
  // so that the solve, not only its iterations, ends by the limit.
  void set_reserve(double seconds) { reserve_ = seconds; }

  // One clock read and one atomic load.  A stop, once seen, stays.
  StopReason Check();
  // Whether `seconds` more of `work`, started now, would end past the
  // limit (or a stop was already seen); such a stop is remembered, and the
  // message names the work.
  bool WouldOverrun(double seconds, const std::string& work);

  double elapsed_seconds() const;
  double time_limit_seconds() const { return limit_; }
  // The asynchronous stop flag (may be null), for work that polls it itself.
  const std::atomic<bool>* flag() const { return flag_; }
  StopReason reason() const { return reason_; }
  // What stopped the solve, for the summary's message; empty when nothing.
  const std::string& message() const { return message_; }

 private:
  Clock::time_point start_;
  double limit_;
  const std::atomic<bool>* flag_;
  double reserve_ = 0.0;
  StopReason reason_ = StopReason::kNone;
  std::string message_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_STOP_CONDITION_H_

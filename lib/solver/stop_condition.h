// When a solve must end early: its time limit, or a stop flag that a signal
// handler or another thread sets.  Checked by the set-up between its long
// parts (the initial repair per zone and agent, the new terms, the
// structure, the start's evaluations), by the outer loop between
// iterations, by the verifier between rows, and by the q-step and
// polishing between trial points and factorisations, so that a stop waits
// for at most one of those.
#ifndef VIGIL_SOLVER_STOP_CONDITION_H_
#define VIGIL_SOLVER_STOP_CONDITION_H_

#include <atomic>
#include <chrono>
#include <functional>
#include <string>

namespace vigil::internal {

enum class StopReason { kNone, kTimeLimit, kUserStop };

// The part of a solve a check happens in; a stop's message names it.
enum class SolvePhase {
  kSetUp,          // options, start, presolve
  kInitialRepair,  // RepairInitialGuess
  kTerms,          // the constraints' new terms for the start
  kStructure,      // the Jacobian's and normal matrix's structure, analysis
  kStart,          // penalties, duals, the start's objective and verification
  kIterations,     // the outer loop and everything inside it
};

const char* ToString(SolvePhase phase);

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;
  // Seen at every Check() with the phase it happens in; true stops the
  // solve as a user stop would.  A test's way of stopping at the n-th
  // check of a solve without a clock.
  using PollHook = std::function<bool(SolvePhase)>;

  // flag may be null (no asynchronous stop); time_limit_seconds may be
  // infinite.
  StopCondition(Clock::time_point start, double time_limit_seconds,
                const std::atomic<bool>* flag);

  // Seconds kept back from the limit for ending the solve (the final
  // verification and objective): the checks below fire that much earlier,
  // so that the solve, not only its iterations, ends by the limit.
  void set_reserve(double seconds) { reserve_ = seconds; }
  void set_phase(SolvePhase phase) { phase_ = phase; }
  SolvePhase phase() const { return phase_; }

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

  // Installs the hook every StopCondition calls (empty: none); set it only
  // while no solve runs.
  static void SetPollHook(PollHook hook);

 private:
  void Stop(StopReason reason, const std::string& what);

  Clock::time_point start_;
  double limit_;
  const std::atomic<bool>* flag_;
  double reserve_ = 0.0;
  SolvePhase phase_ = SolvePhase::kIterations;  // the solve sets it
  StopReason reason_ = StopReason::kNone;
  std::string message_;
};

// A stop check for work that takes a predicate (the verifier): true once
// `stop` (may be null) has stopped.
std::function<bool()> StopPredicate(StopCondition* stop);

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_STOP_CONDITION_H_

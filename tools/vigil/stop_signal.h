// SIGINT/SIGTERM during a solve: the first signal asks the solver to stop
// (SolverOptions::stop_flag: before its next factorisation or trial point,
// so the plan is still written); a second one terminates as usual.
#ifndef VIGIL_TOOLS_VIGIL_STOP_SIGNAL_H_
#define VIGIL_TOOLS_VIGIL_STOP_SIGNAL_H_

#include <atomic>
#include <csignal>

namespace vigil::cli {

// Installs the handlers for its lifetime (one instance at a time).
class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  bool requested() const;
  int signal() const;  // the signal received, 0 when none
  // Set by the handler: for SolverOptions::stop_flag.
  const std::atomic<bool>* flag() const;

 private:
  struct sigaction previous_int_, previous_term_;
};

}  // namespace vigil::cli

#endif  // VIGIL_TOOLS_VIGIL_STOP_SIGNAL_H_

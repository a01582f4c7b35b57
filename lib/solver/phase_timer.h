// Wall-clock accounting of the solver's phases.
#ifndef VIGIL_SOLVER_PHASE_TIMER_H_
#define VIGIL_SOLVER_PHASE_TIMER_H_

#include <chrono>

namespace vigil::internal {

// Seconds per phase.  The phases are exclusive (see ScopedTimer), so they
// add up to the wall time spent inside any of them.
struct PhaseTimes {
  // Inside the q-step.
  double objective = 0.0, jacobian = 0.0, normal_assembly = 0.0,
         factorization = 0.0, projection = 0.0;
  double q_step = 0.0;  // the rest of the q-step (LM bookkeeping)
  // Around it.
  double setup = 0.0;     // options, initial repair, first terms and duals
  double presolve = 0.0;  // reachability of the unions' members
  double analysis = 0.0;  // structure and symbolic factorisations
  double duals = 0.0;     // z and u updates (their projection included)
  double residuals = 0.0, verifier = 0.0;
  double penalty = 0.0;    // rho rule and infeasibility detector
  double terms = 0.0;      // constraints' UpdateTerms and new rows
  double callbacks = 0.0;  // the caller's iteration callbacks
  double polish = 0.0, finish = 0.0;
  int num_factorizations = 0, num_analyses = 0;
};

// Adds the lifetime of the object to *seconds, less the lifetime of the
// timers nested inside it on the same thread: a phase that calls another
// is charged only its own time, so the phases never count a second twice
// and a coarse timer round a block accounts for whatever its inner
// timers do not.
class ScopedTimer {
 public:
  explicit ScopedTimer(double* seconds)
      : seconds_(seconds), outer_(innermost_), start_(Clock::now()) {
    if (outer_ != nullptr) outer_->ChargeUntil(start_);
    innermost_ = this;
  }
  ~ScopedTimer() {
    const Clock::time_point now = Clock::now();
    ChargeUntil(now);
    innermost_ = outer_;
    if (outer_ != nullptr) outer_->start_ = now;
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  using Clock = std::chrono::steady_clock;
  void ChargeUntil(Clock::time_point now) {
    *seconds_ += std::chrono::duration<double>(now - start_).count();
    start_ = now;
  }

  static inline thread_local ScopedTimer* innermost_ = nullptr;
  double* seconds_;
  ScopedTimer* outer_;
  Clock::time_point start_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_PHASE_TIMER_H_

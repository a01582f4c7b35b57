// Wall-clock accounting of the solver's phases.
#ifndef VIGIL_SOLVER_PHASE_TIMER_H_
#define VIGIL_SOLVER_PHASE_TIMER_H_

#include <chrono>

namespace vigil::internal {

struct PhaseTimes {
  double objective = 0.0, jacobian = 0.0, factorization = 0.0, projection = 0.0,
         analysis = 0.0;
  int num_factorizations = 0, num_analyses = 0;
};

// Adds the lifetime of the object to *seconds.
class ScopedTimer {
 public:
  explicit ScopedTimer(double* seconds)
      : seconds_(seconds), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    *seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
            .count();
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double* seconds_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_PHASE_TIMER_H_

// Wall and process-CPU time since a start.  The machine the benchmark runs
// on may be shared, so both are reported: CPU time is the fair measure
// under load (both solvers run on one thread), wall time the one users feel.
#ifndef VIGIL_BENCH_IPOPT_STOPWATCH_H_
#define VIGIL_BENCH_IPOPT_STOPWATCH_H_

#include <time.h>

#include <chrono>

namespace vigil::bench {

struct Elapsed {
  double wall = 0.0, cpu = 0.0;  // seconds
  Elapsed operator-(const Elapsed& o) const {
    return {wall - o.wall, cpu - o.cpu};
  }
  Elapsed& operator+=(const Elapsed& o) {
    wall += o.wall;
    cpu += o.cpu;
    return *this;
  }
};

class Stopwatch {
 public:
  Stopwatch() { Restart(); }
  void Restart() {
    wall_ = std::chrono::steady_clock::now();
    cpu_ = CpuSeconds();
  }
  Elapsed Read() const {
    return {
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_)
            .count(),
        CpuSeconds() - cpu_};
  }

 private:
  static double CpuSeconds() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) +
           1e-9 * static_cast<double>(t.tv_nsec);
  }

  std::chrono::steady_clock::time_point wall_;
  double cpu_ = 0.0;
};

}  // namespace vigil::bench

#endif  // VIGIL_BENCH_IPOPT_STOPWATCH_H_

// Wall-clock seconds of a command's phases (load, solve, plan, audit,
// write...), printed on stderr by -v: the solver's summary times only the
// solve, and at scale the rest of a command takes seconds too.
#ifndef VIGIL_TOOLS_VIGIL_COMMAND_CLOCK_H_
#define VIGIL_TOOLS_VIGIL_COMMAND_CLOCK_H_

#include <chrono>
#include <ctime>
#include <string>
#include <vector>

namespace vigil::cli {

class CommandClock {
 public:
  CommandClock()
      : start_(Clock::now()), last_(start_), last_cpu_(std::clock()) {}
  // Charges the wall and process CPU time since the previous mark (or the
  // clock's start) to `phase`.
  void Mark(std::string phase);
  // "load 3.10 s (CPU 1.20 s), ..., total 12.3 s (CPU 5.1 s)": on a
  // loaded machine the wall times mostly measure waiting.
  std::string Report() const;
  // Wall seconds since the clock's start.
  double elapsed_seconds() const;

 private:
  using Clock = std::chrono::steady_clock;
  struct Phase {
    std::string name;
    double wall, cpu;
  };
  Clock::time_point start_, last_;
  std::clock_t last_cpu_;
  std::vector<Phase> phases_;
};

}  // namespace vigil::cli

#endif  // VIGIL_TOOLS_VIGIL_COMMAND_CLOCK_H_

#include "command_clock.h"

#include <cstdio>

namespace vigil::cli {
namespace {

std::string Seconds(double wall, double cpu) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.3g s (CPU %.3g s)", wall, cpu);
  return buffer;
}

}  // namespace

void CommandClock::Mark(std::string phase) {
  const Clock::time_point now = Clock::now();
  const std::clock_t cpu = std::clock();
  phases_.push_back({std::move(phase),
                     std::chrono::duration<double>(now - last_).count(),
                     static_cast<double>(cpu - last_cpu_) / CLOCKS_PER_SEC});
  last_ = now;
  last_cpu_ = cpu;
}

double CommandClock::elapsed_seconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

std::string CommandClock::Report() const {
  std::string out;
  double wall = 0.0, cpu = 0.0;
  for (const Phase& phase : phases_) {
    out += phase.name + " " + Seconds(phase.wall, phase.cpu) + ", ";
    wall += phase.wall;
    cpu += phase.cpu;
  }
  return out + "total " + Seconds(wall, cpu);
}

}  // namespace vigil::cli

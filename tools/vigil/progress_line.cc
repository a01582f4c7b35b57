#include "progress_line.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace vigil::cli {

bool ShowProgressLine(bool stderr_is_terminal, bool verbose) {
  return stderr_is_terminal && !verbose;
}

std::string ProgressText(const IterationSummary& it,
                         double time_limit_seconds) {
  char limit[32] = "";
  if (std::isfinite(time_limit_seconds)) {
    std::snprintf(limit, sizeof(limit), " / %.0f s", time_limit_seconds);
  }
  char line[160];
  std::snprintf(line, sizeof(line),
                "iteration %d  violation %.3e m  objective %.6g  %.1f s%s",
                it.iteration, it.worst_violation, it.objective, it.seconds,
                limit);
  return line;
}

ProgressLine::ProgressLine(std::ostream* out, double time_limit_seconds)
    : out_(out), time_limit_(time_limit_seconds) {}

ProgressLine::~ProgressLine() { End(); }

void ProgressLine::Update(const IterationSummary& it) {
  if (drawn_ && it.seconds - last_drawn_ < 1.0 / kRedrawsPerSecond) return;
  // Carriage return, the text, then "erase to the end of the line" (ANSI
  // EL), so a shorter line leaves nothing of the longer one behind.
  *out_ << '\r' << ProgressText(it, time_limit_) << "\x1b[K" << std::flush;
  drawn_ = true;
  last_drawn_ = it.seconds;
}

IterationCallback ProgressLine::Callback() {
  return [this](const IterationSummary& it) {
    Update(it);
    return CallbackResult::kContinue;
  };
}

void ProgressLine::End() {
  if (!drawn_) return;
  *out_ << '\n' << std::flush;
  drawn_ = false;
}

}  // namespace vigil::cli

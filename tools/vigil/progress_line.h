// `vigil solve` on a terminal: one line on stderr, rewritten in place after
// each iteration, with the iteration, the verifier's worst violation, the
// objective and the elapsed time against the limit.  Off a terminal it is
// not shown (-v prints the full table instead).
#ifndef VIGIL_TOOLS_VIGIL_PROGRESS_LINE_H_
#define VIGIL_TOOLS_VIGIL_PROGRESS_LINE_H_

#include <iosfwd>
#include <string>

#include "vigil/solver.h"

namespace vigil::cli {

// Whether the line is shown: on a terminal, unless -v prints the table.
bool ShowProgressLine(bool stderr_is_terminal, bool verbose);

// The line's text (no control characters).
std::string ProgressText(const IterationSummary& it, double time_limit_seconds);

class ProgressLine {
 public:
  // Writes to *out (a terminal); time_limit_seconds may be infinite.
  ProgressLine(std::ostream* out, double time_limit_seconds);
  ~ProgressLine();  // ends the line, so that later output starts afresh
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Rewrites the line; at most kRedrawsPerSecond times a second of the
  // solve's clock (the first iteration is always drawn).
  void Update(const IterationSummary& it);
  // A callback for SolverOptions::callbacks that calls Update; it never
  // stops the solve.  The object must outlive the solve.
  IterationCallback Callback();
  // Ends the line (a newline) if one was drawn; idempotent.
  void End();

  static constexpr double kRedrawsPerSecond = 10.0;

 private:
  std::ostream* out_;
  double time_limit_;
  double last_drawn_ = -1.0;  // solve seconds of the last redraw
  bool drawn_ = false;
};

}  // namespace vigil::cli

#endif  // VIGIL_TOOLS_VIGIL_PROGRESS_LINE_H_

// The live progress line of `vigil solve` (tools/vigil/progress_line.h),
// with the "is a terminal" decision injected.
#include "progress_line.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <sstream>

#include "vigil/solver.h"

namespace vigil::cli {
namespace {

IterationSummary At(int iteration, double seconds) {
  IterationSummary it;
  it.iteration = iteration;
  it.seconds = seconds;
  it.objective = 7.25;
  it.worst_violation = 0.5;
  return it;
}

long Count(const std::string& s, char c) {
  return std::count(s.begin(), s.end(), c);
}

TEST(ProgressLine, ShownOnATerminalUnlessVerbose) {
  EXPECT_TRUE(ShowProgressLine(/*stderr_is_terminal=*/true, false));
  EXPECT_FALSE(ShowProgressLine(true, /*verbose=*/true));  // the table instead
  EXPECT_FALSE(ShowProgressLine(false, false));
  EXPECT_FALSE(ShowProgressLine(false, true));
}

TEST(ProgressLine, TextHoldsTheFiguresAndTheLimit) {
  const std::string limited = ProgressText(At(12, 41.25), 600.0);
  EXPECT_NE(limited.find("12"), std::string::npos);
  EXPECT_NE(limited.find("5.000e-01"), std::string::npos);  // violation
  EXPECT_NE(limited.find("7.25"), std::string::npos);       // objective
  EXPECT_NE(limited.find("41.2"), std::string::npos);       // elapsed
  EXPECT_NE(limited.find("600"), std::string::npos);        // the limit
  const std::string unlimited =
      ProgressText(At(12, 41.25), std::numeric_limits<double>::infinity());
  EXPECT_EQ(unlimited.find("600"), std::string::npos);
  EXPECT_EQ(unlimited.find("inf"), std::string::npos);
  EXPECT_LT(unlimited.size(), limited.size());
}

// One line rewritten in place: carriage returns, no newline until End().
TEST(ProgressLine, RewritesOneLineAndEndsItOnce) {
  std::ostringstream out;
  {
    ProgressLine line(&out, 60.0);
    line.Update(At(1, 0.0));
    line.Update(At(2, 0.5));
    line.Update(At(3, 1.0));
    EXPECT_EQ(Count(out.str(), '\r'), 3);
    EXPECT_EQ(Count(out.str(), '\n'), 0);
    line.End();
    line.End();
    EXPECT_EQ(Count(out.str(), '\n'), 1);
  }
  EXPECT_EQ(Count(out.str(), '\n'), 1);  // the destructor adds none
  EXPECT_NE(out.str().find("iteration 3"), std::string::npos);
}

// Fast iterations do not flood the terminal: redraws follow the solve's
// clock, the first iteration is always drawn.
TEST(ProgressLine, RedrawsAtMostTenTimesASecond) {
  std::ostringstream out;
  ProgressLine line(&out, 60.0);
  // 250 iterations of 1 ms: drawn at 1 ms and about 0.1 and 0.2 s.
  for (int k = 1; k <= 250; ++k) line.Update(At(k, 0.001 * k));
  EXPECT_EQ(Count(out.str(), '\r'), 3);
}

TEST(ProgressLine, NothingDrawnNothingWritten) {
  std::ostringstream out;
  { ProgressLine line(&out, 60.0); }
  EXPECT_TRUE(out.str().empty());
}

// Through SolverOptions::callbacks: drawn during a solve, never stopping it.
TEST(ProgressLine, FollowsASolveThroughItsCallback) {
  Problem problem(2, 10, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(5, 0), {}});
  problem.AddAgent({"b", Eigen::Vector2d(0, 2), Eigen::Vector2d(5, 2), {}});
  problem.AddMeeting("meet", 0, 1, StepWindow{4, 6}, 0.1);
  std::ostringstream out;
  ProgressLine line(&out, 30.0);
  SolverOptions options;
  options.callbacks.push_back(line.Callback());
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  line.End();
  EXPECT_NE(summary.status, SolverStatus::kUserStop);
  EXPECT_GE(summary.iterations, 1);
  EXPECT_GE(Count(out.str(), '\r'), 1);
  EXPECT_EQ(Count(out.str(), '\n'), 1);
  EXPECT_NE(out.str().find("iteration 1 "), std::string::npos);
}

}  // namespace
}  // namespace vigil::cli

// The solver's phase clocks: exclusive (no second counted twice), and every
// part of a solve on one.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "solver/phase_timer.h"
#include "solver_test_problems.h"

namespace vigil {
namespace {

using internal::ScopedTimer;
using testing::DetourProblem;

double Since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

// A phase inside another (the same one or not) is charged only to itself:
// the clocks never add up to more than the wall time.
TEST(ScopedTimer, NestedPhasesAreExclusive) {
  double outer = 0.0, inner = 0.0;
  const auto start = std::chrono::steady_clock::now();
  {
    ScopedTimer a(&outer);
    {
      ScopedTimer b(&inner);
      ScopedTimer c(&outer);  // the same clock again, nested
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const double wall = Since(start);
  EXPECT_LE(outer + inner, wall);
  EXPECT_GT(outer, 0.0);
  EXPECT_GE(inner, 0.0);
}

TEST(ScopedTimer, SequentialPhasesAddUp) {
  double x = 0.0, y = 0.0;
  const auto start = std::chrono::steady_clock::now();
  {
    ScopedTimer a(&x);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  {
    ScopedTimer b(&y);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_LE(x + y, Since(start));
  EXPECT_GT(x, 0.0);
  EXPECT_GT(y, 0.0);
}

// Each phase a solve goes through has run on its clock, and the clocks
// together stay within the solve's wall time.
TEST(SolverPhases, EveryPhaseOfASolveIsTimed) {
  Problem problem = DetourProblem();
  Trajectory q = problem.StraightLine();
  SolverOptions options;
  int calls = 0;
  options.callbacks.push_back([&calls](const IterationSummary&) {
    ++calls;
    return CallbackResult::kContinue;
  });
  SolverSummary s;
  Solve(options, &problem, &q, &s);
  ASSERT_GT(s.iterations, 1);
  ASSERT_GT(calls, 0);
  for (const double phase :
       {s.setup_seconds, s.presolve_seconds, s.analysis_seconds,
        s.objective_seconds, s.jacobian_seconds, s.normal_assembly_seconds,
        s.factorization_seconds, s.projection_seconds, s.q_step_seconds,
        s.dual_update_seconds, s.residual_seconds, s.verifier_seconds,
        s.penalty_seconds, s.terms_seconds, s.callback_seconds,
        s.finish_seconds}) {
    EXPECT_GT(phase, 0.0);
  }
  EXPECT_GE(s.polish_seconds, 0.0);
  EXPECT_LE(s.TimedSeconds(), s.total_seconds);
  EXPECT_GT(s.TimedSeconds(), 0.0);
  EXPECT_EQ(s.polish_seconds > 0.0, s.polish_ran);
}

}  // namespace
}  // namespace vigil

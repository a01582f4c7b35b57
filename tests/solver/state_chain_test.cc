// A verdict reached while resuming a cold solve's state is checked from the
// schedule start as one solve of all the iterations would check it: N + N
// iterations from the state equal 2 N in one solve, also when the verdict
// falls in the second half and the schedule start overrules it.
#include <gtest/gtest.h>

#include <string>

#include "vigil/scenario.h"
#include "vigil/solver.h"

namespace vigil {
namespace {

// ADMM reaches a local infeasibility verdict after 100 iterations from the
// straight line (at 144); the schedule start then finds a feasible plan.
Scenario Case() {
  return LoadScenario(std::string(VIGIL_SOURCE_DIR) +
                      "/bench/suite/problems/cases/separation-free-end.yaml");
}

SolverOptions Options(const Scenario& s, int iterations) {
  SolverOptions options = s.solver;
  options.method = SolverMethod::kAdmm;
  options.num_threads = 1;
  options.max_iterations = iterations;
  return options;
}

TEST(StateChain, AVerdictAfterResumingIsCheckedAsInOneSolve) {
  constexpr int kHalf = 100;
  Scenario whole_case = Case();
  Trajectory whole = whole_case.problem.StraightLine();
  SolverSummary whole_summary;
  Solve(Options(whole_case, 2 * kHalf), &whole_case.problem, &whole,
        &whole_summary);
  // The case's premise: a verdict in the second half, overruled.
  ASSERT_NE(whole_summary.message.find("schedule start"), std::string::npos)
      << whole_summary.message;

  Scenario split_case = Case();
  Trajectory q = split_case.problem.StraightLine();
  SolverSummary first, resumed;
  SolverState state;
  Solve(Options(split_case, kHalf), &split_case.problem, &q, &first, &state);
  ASSERT_EQ(first.status, SolverStatus::kMaxIterations);
  Solve(Options(split_case, kHalf), &split_case.problem, &q, &resumed, &state);
  // The summary is the schedule start's solve (a cold one), as in one solve.
  EXPECT_EQ(resumed.status, whole_summary.status);
  EXPECT_EQ(resumed.iterations, whole_summary.iterations);
  EXPECT_EQ(q.data(), whole.data());
}

}  // namespace
}  // namespace vigil

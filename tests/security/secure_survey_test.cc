// SecureSolve (both) on the shipped survey scenario under each solver
// method: the information map moves the paths between solves, so which
// steps the meetings take decides whether the budget suffices.  A program
// of its own: each run takes seconds.
#include <gtest/gtest.h>

#include <string>

#include "support/solver_methods.h"
#include "vigil/audit.h"
#include "vigil/scenario.h"
#include "vigil/secure_solve.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

class SurveyMethod : public ::testing::TestWithParam<SolverMethod> {};

// Every meeting splits an insecure gap into pieces the plan keeps clear
// where it can, so the default budget makes survey secure under either
// method; the independent audit and verifier confirm the plan.
TEST_P(SurveyMethod, BothIsSecureWithinTheBudget) {
  Scenario s = LoadScenario(std::string(VIGIL_SOURCE_DIR) +
                            "/scenarios/security/survey.yaml");
  s.solver.method = GetParam();
  Trajectory q = s.problem.StraightLine();
  SecureSolveOptions secure;  // both, carried duals, budget 8
  SecureSolveSummary summary;
  SecureSolve(s.solver, *s.observation, s.protected_zones, secure, &s.problem,
              &q, &summary);
  ASSERT_TRUE(summary.Succeeded()) << summary.message;
  EXPECT_EQ(summary.solver.status, SolverStatus::kConverged);
  EXPECT_LE(static_cast<int>(summary.meetings.size()), secure.budget);
  EXPECT_EQ(summary.solves, static_cast<int>(summary.meetings.size()) + 1);
  EXPECT_TRUE(
      AuditPlan(s.problem, q, *s.observation, s.protected_zones).secure);
  EXPECT_TRUE(Verify(s.problem, q).Feasible(1e-6));
}

INSTANTIATE_TEST_SUITE_P(SecureSolve, SurveyMethod, testing::kEveryMethod,
                         testing::MethodName);

}  // namespace
}  // namespace vigil

// SecureSolve on the shipped patrol and survey scenarios, with and without
// carrying the solver's state over between re-solves, under each method, and
// meetings alone on survey for comparison.  Prints the iterations of every
// solve (docs/security.md quotes them).  A program of its own: the survey
// solves take seconds.  The runs that only measure (survey with the duals
// reset, meetings alone on survey) run with VIGIL_SECURE_MEASURE=1.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "support/solver_methods.h"
#include "vigil/audit.h"
#include "vigil/scenario.h"
#include "vigil/secure_solve.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

std::string Iterations(const std::vector<int>& iterations) {
  std::ostringstream text;
  for (size_t i = 0; i < iterations.size(); ++i) {
    text << (i ? " " : "") << iterations[i];
  }
  return text.str();
}

// Runs SecureSolve on a shipped scenario; prints the iterations of each
// solve (docs/security.md quotes them).
Scenario Shipped(const std::string& file) {
  return LoadScenario(std::string(VIGIL_SOURCE_DIR) + "/scenarios/security/" +
                      file);
}

SecureSolveSummary SecureSolveScenario(const std::string& file,
                                       SecureMethod method, bool carry,
                                       Scenario* s, Trajectory* q) {
  SecureSolveOptions secure;
  const char* solver = ToString(s->solver.method);
  secure.method = method;
  secure.carry_duals = carry;
  SecureSolveSummary summary;
  SecureSolve(s->solver, *s->observation, s->protected_zones, secure,
              &s->problem, q, &summary);
  int resolves = 0;
  for (size_t i = 1; i < summary.solve_iterations.size(); ++i) {
    resolves += summary.solve_iterations[i];
  }
  std::printf(
      "%s, %s, %s, duals %s: %s; %zu meetings, %zu reach sets, iterations "
      "%s (re-solves %d)\n",
      file.c_str(), solver, ToString(method), carry ? "carried" : "reset",
      summary.message.c_str(), summary.meetings.size(),
      summary.reach_constraints.size(),
      Iterations(summary.solve_iterations).c_str(), resolves);
  return summary;
}

// With and without carrying the duals over: the re-solves of the carried
// runs resume the solver's state (warm_start "used"), the others start
// afresh.  Every run that ends secure passes the independent audit and the
// verifier; patrol and the default (carried) survey run must end secure.
// Under the augmented Lagrangian the carried survey run spends its budget
// of 8 meetings before it is secure, so survey runs with ADMM only (and
// with the augmented Lagrangian when measuring).
bool Measuring() {
  const char* flag = std::getenv("VIGIL_SECURE_MEASURE");
  return flag != nullptr && std::string(flag) == "1";
}

class SecureSolveShippedByMethod : public testing::EveryMethod {};

TEST_P(SecureSolveShippedByMethod, DualCarryOver) {
  const bool admm = GetParam() == SolverMethod::kAdmm;
  for (const auto& [file, carry] :
       {std::pair{"patrol.yaml", false}, std::pair{"patrol.yaml", true},
        std::pair{"survey.yaml", false}, std::pair{"survey.yaml", true}}) {
    const bool survey = std::string(file) == "survey.yaml";
    if (survey && (!carry || !admm) && !Measuring()) continue;
    SCOPED_TRACE(std::string(file) + (carry ? " carry" : ""));
    Scenario s = Shipped(file);
    s.solver.method = GetParam();
    Trajectory q = s.problem.StraightLine();
    const SecureSolveSummary summary =
        SecureSolveScenario(file, SecureMethod::kBoth, carry, &s, &q);
    EXPECT_EQ(static_cast<int>(summary.solve_iterations.size()),
              summary.solves);
    if (!survey || (carry && admm)) {
      EXPECT_TRUE(summary.Succeeded()) << summary.message;
    }
    if (!summary.Succeeded()) continue;
    EXPECT_TRUE(
        AuditPlan(s.problem, q, *s.observation, s.protected_zones).secure);
    EXPECT_TRUE(Verify(s.problem, q).Feasible(1e-6));
    ASSERT_GT(summary.solves, 1);
    EXPECT_EQ(summary.solver.warm_start, carry ? "used" : "");
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, SecureSolveShippedByMethod,
                         testing::kEveryMethod, testing::MethodName);

// On survey the re-solves move the paths: meetings alone spend the budget
// (printed for docs/security.md, not asserted: that is the solver's
// behaviour), while both (above) locks secure gaps and succeeds.
TEST(SecureSolveShipped, MeetingsOnlyOnSurveyForComparison) {
  if (!Measuring()) GTEST_SKIP() << "set VIGIL_SECURE_MEASURE=1 to measure";
  Scenario s = Shipped("survey.yaml");
  s.solver.method = SolverMethod::kAdmm;  // beside the carried ADMM run
  Trajectory q = s.problem.StraightLine();
  const SecureSolveSummary summary =
      SecureSolveScenario("survey.yaml", SecureMethod::kMeetings, true, &s, &q);
  EXPECT_GE(summary.solves, 1);
  if (summary.Succeeded()) {
    EXPECT_TRUE(
        AuditPlan(s.problem, q, *s.observation, s.protected_zones).secure);
  }
}

}  // namespace
}  // namespace vigil

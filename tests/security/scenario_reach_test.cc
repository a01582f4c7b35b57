// Secure by construction from a scenario file alone: the shipped escort
// scenario's observation.enforce adds reach-set constraints, and the plan
// `Solve` returns passes the independent audit and the verifier.  Without
// the field the same scenario plans an insecure route.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "vigil/audit.h"
#include "vigil/reach_set_constraint.h"
#include "vigil/scenario.h"
#include "vigil/solver.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

const std::string kEscort =
    std::string(VIGIL_SOURCE_DIR) + "/scenarios/security/escort.yaml";

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Solves from straight lines; the status must be CONVERGED.
Trajectory SolveScenario(Scenario* s) {
  Trajectory q = s->problem.StraightLine();
  SolverSummary summary;
  Solve(s->solver, &s->problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  return q;
}

TEST(ScenarioReach, EscortIsSecureByConstruction) {
  Scenario s = LoadScenario(kEscort);
  ASSERT_TRUE(s.observation.has_value());
  // Scheduled observations 0, 6, 14, 20 for both agents: 3 gaps each.
  int reach = 0;
  for (int c = 0; c < s.problem.num_constraints(); ++c) {
    reach += s.problem.constraint(c).type() == "reach";
  }
  EXPECT_EQ(reach, 6);
  const Trajectory q = SolveScenario(&s);
  const VerificationReport verified = Verify(s.problem, q);
  EXPECT_TRUE(verified.Feasible(1e-6)) << verified.Table(1e-6);
  const AuditReport audit =
      AuditPlan(s.problem, q, *s.observation, s.protected_zones);
  EXPECT_TRUE(audit.secure) << audit.FullReport(s.problem);
  const std::vector<int> expected = {0, 6, 14, 20};
  EXPECT_EQ(audit.observed_steps[0], expected);
  ASSERT_TRUE(audit.closest.has_value());
  EXPECT_LE(audit.closest->depth, 0.0);
}

TEST(ScenarioReach, WithoutEnforceTheEscortIsInsecure) {
  std::string text = ReadText(kEscort);
  const size_t at = text.find("  enforce:");
  ASSERT_NE(at, std::string::npos);
  text.erase(at, text.find('\n', at) - at);
  Scenario s = ParseScenario(text, kEscort);
  const Trajectory q = SolveScenario(&s);
  const AuditReport audit =
      AuditPlan(s.problem, q, *s.observation, s.protected_zones);
  EXPECT_FALSE(audit.secure);
  ASSERT_FALSE(audit.breaches.empty());
  EXPECT_EQ(audit.breaches[0].zone, "vault");
}

}  // namespace
}  // namespace vigil

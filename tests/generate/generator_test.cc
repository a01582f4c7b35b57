#include "vigil/generator.h"

#include <gtest/gtest.h>

#include "vigil/scenario.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

GeneratorOptions Options(int agents, int steps, std::uint64_t seed) {
  GeneratorOptions o;
  o.agents = agents;
  o.steps = steps;
  o.seed = seed;
  return o;
}

TEST(GeneratorTest, SameSeedSameTextOtherSeedOtherText) {
  const auto a = GenerateScenario(Options(12, 60, 7));
  const auto b = GenerateScenario(Options(12, 60, 7));
  const auto c = GenerateScenario(Options(12, 60, 8));
  EXPECT_EQ(a.yaml, b.yaml);
  EXPECT_EQ(a.reference.data(), b.reference.data());
  EXPECT_NE(a.yaml, c.yaml);
}

TEST(GeneratorTest, ReferenceTrajectoryIsFeasibleForTheLoadedScenario) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto generated = GenerateScenario(Options(30, 120, seed));
    Scenario scenario = ParseScenario(generated.yaml, "generated.yaml");
    ASSERT_EQ(scenario.problem.num_agents(), 30);
    ASSERT_TRUE(
        generated.reference.SameShape(scenario.problem.NewTrajectory()));
    const VerificationReport report =
        Verify(scenario.problem, generated.reference);
    EXPECT_LE(report.worst, 1e-9)
        << "seed " << seed << ": " << report.worst_name << "\n"
        << report.Table(1e-9);
  }
}

TEST(GeneratorTest, ConstraintCountsFollowTheAgentCount) {
  const auto g = GenerateScenario(Options(60, 200, 5));
  EXPECT_GE(g.num_zones, 60 / 3 - 5);
  EXPECT_LE(g.num_zones, 60 / 3);
  EXPECT_GE(g.num_meetings, 60 / 2);  // most attempts succeed with slack
  EXPECT_LE(g.num_meetings, 60);
  EXPECT_EQ(g.num_waypoints, 60 / 3);
}

TEST(GeneratorTest, SwitchesTurnKindsOff) {
  GeneratorOptions o = Options(9, 50, 3);
  o.zones = o.meetings = o.waypoints = o.map = false;
  const auto g = GenerateScenario(o);
  EXPECT_EQ(g.num_zones + g.num_meetings + g.num_waypoints, 0);
  Scenario scenario = ParseScenario(g.yaml, "generated.yaml");
  EXPECT_EQ(scenario.problem.information(), nullptr);
  // Travel bounds (one per agent) and the keep-in box remain.
  EXPECT_EQ(scenario.problem.num_constraints(), 9 + 1);
}

TEST(GeneratorTest, RejectsBadOptions) {
  GeneratorOptions o;
  o.agents = 0;
  EXPECT_NE(o.Validate().find("agents"), std::string::npos);
  EXPECT_THROW(GenerateScenario(o), std::invalid_argument);
  o = GeneratorOptions{};
  o.speed_slack = 0.5;
  EXPECT_NE(o.Validate().find("speed_slack"), std::string::npos);
}

}  // namespace
}  // namespace vigil

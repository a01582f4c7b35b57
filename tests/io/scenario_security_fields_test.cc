// The security fields of scenarios: protected obstacles and the
// observation model (rejections are in scenario_rejection_test.cc).
#include <gtest/gtest.h>

#include <string>

#include "io_test_util.h"
#include "vigil/constraints.h"
#include "vigil/scenario.h"

namespace vigil {
namespace {

std::string Plus(const std::string& extra) {
  return std::string(testing::kBaseScenario) + extra;
}

TEST(ScenarioSecurityFields, AbsentMeansNoSecurityModel) {
  const Scenario s = ParseScenario(testing::kBaseScenario, "base.yaml");
  EXPECT_FALSE(s.observation.has_value());
  EXPECT_TRUE(s.protected_zones.empty());
}

TEST(ScenarioSecurityFields, ReadsObservationAndProtectedZones) {
  const Scenario s = ParseScenario(
      Plus("observation: {distance: 1.25, checkpoints: [goal, start]}\n"
           "obstacles:\n"
           "  - {name: vault, box: {min: [1, 3], max: [2, 4]}, protected: "
           "true}\n"
           "  - {name: rock, box: {min: [3, 1], max: [4, 2]}, protected: "
           "false}\n"
           "  - {name: pool, polygon: [[6, 6], [7, 6], [7, 7]], protected: "
           "true}\n"),
      "s.yaml");
  ASSERT_TRUE(s.observation.has_value());
  EXPECT_DOUBLE_EQ(s.observation->distance, 1.25);
  EXPECT_TRUE(s.observation->start_checkpoint);
  EXPECT_TRUE(s.observation->goal_checkpoint);
  ASSERT_EQ(s.protected_zones.size(), 2u);
  EXPECT_EQ(s.protected_zones[0].name, "vault");
  EXPECT_TRUE(s.protected_zones[0].zone.Contains(Eigen::Vector2d(1.5, 3.5)));
  EXPECT_FALSE(s.protected_zones[0].zone.Contains(Eigen::Vector2d(3.5, 1.5)));
  EXPECT_EQ(s.protected_zones[1].name, "pool");
  EXPECT_TRUE(s.protected_zones[1].zone.Contains(Eigen::Vector2d(6.9, 6.5)));
  // Protected zones stay forbidden: all three are zone constraints.
  for (const char* name : {"vault", "rock", "pool"}) {
    EXPECT_NE(
        dynamic_cast<const ZoneConstraint*>(s.problem.FindConstraint(name)),
        nullptr)
        << name;
  }
}

TEST(ScenarioSecurityFields, CheckpointsAreOptional) {
  for (const char* checkpoints :
       {"", ", checkpoints: []", ", checkpoints: [start]",
        ", checkpoints: [goal]"}) {
    const Scenario s = ParseScenario(
        Plus(std::string("observation: {distance: 2") + checkpoints + "}\n"),
        "s.yaml");
    ASSERT_TRUE(s.observation.has_value()) << checkpoints;
    const std::string text = checkpoints;
    EXPECT_EQ(s.observation->start_checkpoint,
              text.find("start") != std::string::npos);
    EXPECT_EQ(s.observation->goal_checkpoint,
              text.find("goal") != std::string::npos);
  }
}

TEST(ScenarioSecurityFields, ObservationWithoutProtectedZonesIsAccepted) {
  const Scenario s =
      ParseScenario(Plus("observation: {distance: 2}\n"), "s.yaml");
  ASSERT_TRUE(s.observation.has_value());
  EXPECT_TRUE(s.protected_zones.empty());
}

TEST(ScenarioSecurityFields, ObservationBeyondSeparationIsAccepted) {
  const Scenario s = ParseScenario(
      Plus("separation: 0.5\nobservation: {distance: 0.6}\n"), "s.yaml");
  EXPECT_DOUBLE_EQ(s.observation->distance, 0.6);
}

}  // namespace
}  // namespace vigil

// The loader reports a constraint's broken rule as its spec's Validate()
// states it, at the field that the rule names: one rule, one message, in
// the file and through Problem alike.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io_test_util.h"
#include "vigil/constraint_spec.h"
#include "vigil/scenario.h"

namespace vigil {
namespace {

using testing::Plus;

struct Rule {
  const char* label;
  std::string text;
  std::string field;    // the field path the error is located at
  ConstraintSpec spec;  // the spec as read, whose Validate() fails
};

Eigen::VectorXd V(double x, double y) { return Eigen::Vector2d(x, y); }

std::vector<Rule> Rules() {
  return {
      {"WaypointRadius", Plus("waypoints: [{point: [1, 1], radius: -0.5}]\n"),
       "waypoints[0].radius", WaypointSpec{V(1, 1), -0.5, {0, 10}, {0}}},
      {"MeetingDistance",
       Plus("meetings: [{agents: [r1, r2], window: [2, 3], distance: -1}]\n"),
       "meetings[0].distance", MeetingSpec{{0, 1}, {2, 3}, -1.0}},
      {"MeetingItself",
       Plus("meetings: [{agents: [r2, r2], window: [2, 3], distance: 1}]\n"),
       "meetings[0].agents", MeetingSpec{{1, 1}, {2, 3}, 1.0}},
      {"ZoneMargin",
       Plus("obstacles: [{box: {min: [1, 3], max: [2, 4]}, margin: -1}]\n"),
       "obstacles[0].margin",
       ZoneSpec{ConvexZone::Box(V(1, 3), V(2, 4)), {.margin = -1.0}}},
      {"BoundsReversed", Plus("bounds: {min: [-1, 9], max: [9, -1]}\n"),
       "bounds.max", BoundsSpec{V(-1, 9), V(9, -1)}},
      {"Separation", Plus("separation: 0\n"), "separation",
       SeparationSpec{0.0}},
      {"AgentMaxStep", Plus("  - {name: r3, start: [9, 9], max_step: 0}\n"),
       "agents[2].max_step", TravelBoundSpec{2, 0.0}},
      // The spec's step_to is the entry's `to`.
      {"ReachSetOrder",
       Plus("obstacles:\n"
            "  - {name: vault, box: {min: [1, 3], max: [2, 4]}, protected: "
            "true}\n"
            "meetings: [{agents: [r1, r2], window: [4, 4], distance: 0.8}]\n"
            "observation: {distance: 1, checkpoints: [start, goal], reach: "
            "[{agent: r1, from: 4, to: 0}]}\n"),
       "observation.reach[0].to", ReachSetSpec{0, 4, 0, 1.0, {}, 0.05}},
  };
}

class SpecRule : public ::testing::TestWithParam<Rule> {};

TEST_P(SpecRule, LoaderGivesTheSpecsMessageAtItsField) {
  const Rule& rule = GetParam();
  const std::string expected = Validate(rule.spec);
  ASSERT_FALSE(expected.empty());
  try {
    ParseScenario(rule.text, "s.yaml");
    FAIL() << "accepted:\n" << rule.text;
  } catch (const ScenarioError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.kind(), ScenarioError::Kind::kBadData);
    EXPECT_NE(message.find(": " + rule.field + ": " + expected),
              std::string::npos)
        << message << "\nexpected field " << rule.field << " and " << expected;
  }
}

INSTANTIATE_TEST_SUITE_P(ScenarioLoader, SpecRule, ::testing::ValuesIn(Rules()),
                         [](const ::testing::TestParamInfo<Rule>& info) {
                           return info.param.label;
                         });

}  // namespace
}  // namespace vigil

// The security fields of scenarios: protected obstacles and the
// observation model (rejections are in scenario_rejection_test.cc), and the
// reach-set constraints of observation.enforce / observation.reach (with
// their rejections).
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "io_test_util.h"
#include "vigil/constraints.h"
#include "vigil/reach_set_constraint.h"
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

// Two protected zones and a rock; r1 and r2 meet at steps 4 (one step,
// within the observation distance), 6 (too far to observe) and 7-8 (a
// window: its step is the solver's choice).
std::string Secured(const std::string& observation) {
  return Plus(
      "obstacles:\n"
      "  - {name: vault, box: {min: [1, 3], max: [2, 4]}, protected: true}\n"
      "  - {name: rock, box: {min: [3, 1], max: [4, 2]}}\n"
      "  - {name: pool, box: {min: [6, 6], max: [7, 7]}, protected: true}\n"
      "meetings:\n"
      "  - {agents: [r1, r2], window: [4, 4], distance: 0.8}\n"
      "  - {agents: [r1, r2], window: [6, 6], distance: 1.0}\n"
      "  - {agents: [r2, r1], window: [7, 8], distance: 0.5}\n"
      "observation: " +
      observation + "\n");
}

const ReachSetConstraint* Reach(const Scenario& s, const std::string& name) {
  return dynamic_cast<const ReachSetConstraint*>(
      s.problem.FindConstraint(name));
}

std::vector<std::string> ReachNames(const Scenario& s) {
  std::vector<std::string> names;
  for (int c = 0; c < s.problem.num_constraints(); ++c) {
    if (s.problem.constraint(c).type() == "reach") {
      names.push_back(s.problem.constraint(c).name());
    }
  }
  return names;
}

TEST(ScenarioReachSets, EnforceCoversEveryGapBetweenScheduledObservations) {
  const Scenario s = ParseScenario(
      Secured("{distance: 1, checkpoints: [start, goal], enforce: {margin: "
              "0.2}}"),
      "s.yaml");
  // Scheduled: 0, 4 (one-step meeting within 1 - tolerance), 10.  Step 6's
  // meeting (distance 1 + tolerance > 1) and the 7-8 window do not count.
  const std::vector<std::string> expected = {
      "enforce/r1/0-4", "enforce/r1/4-10", "enforce/r2/0-4", "enforce/r2/4-10"};
  EXPECT_EQ(ReachNames(s), expected);
  const ReachSetConstraint* gap = Reach(s, "enforce/r2/4-10");
  ASSERT_NE(gap, nullptr);
  EXPECT_EQ(gap->agent(), 1);
  EXPECT_EQ(gap->step_from(), 4);
  EXPECT_EQ(gap->step_to(), 10);
  EXPECT_DOUBLE_EQ(gap->margin(), 0.2);
  EXPECT_DOUBLE_EQ(gap->budget(), 1.5 * 6);
  ASSERT_EQ(gap->zones().size(), 2u);  // both protected zones, not the rock
  EXPECT_EQ(gap->zones()[0].name, "vault");
  EXPECT_EQ(gap->zones()[1].name, "pool");
}

TEST(ScenarioReachSets, EnforceDefaultsAndChosenZones) {
  const Scenario s = ParseScenario(
      Secured("{distance: 1, checkpoints: [start, goal], enforce: {zones: "
              "[pool]}}"),
      "s.yaml");
  const ReachSetConstraint* gap = Reach(s, "enforce/r1/0-4");
  ASSERT_NE(gap, nullptr);
  EXPECT_GT(gap->margin(), 0.0);  // the default is positive
  ASSERT_EQ(gap->zones().size(), 1u);
  EXPECT_EQ(gap->zones()[0].name, "pool");
}

TEST(ScenarioReachSets, WithoutEnforceOrReachNoConstraintIsAdded) {
  const Scenario s = ParseScenario(
      Secured("{distance: 1, checkpoints: [start, goal]}"), "s.yaml");
  EXPECT_TRUE(ReachNames(s).empty());
}

TEST(ScenarioReachSets, ExplicitEntries) {
  const Scenario s = ParseScenario(
      Secured("{distance: 1, checkpoints: [start], reach: [{agent: r2, from: "
              "0, to: 4}, {name: late, agent: r1, from: 0, to: 4, margin: "
              "0.5, zones: [vault]}]}"),
      "s.yaml");
  const std::vector<std::string> expected = {"reach/r2/0-4", "late"};
  EXPECT_EQ(ReachNames(s), expected);
  const ReachSetConstraint* late = Reach(s, "late");
  ASSERT_NE(late, nullptr);
  EXPECT_EQ(late->agent(), 0);
  EXPECT_DOUBLE_EQ(late->margin(), 0.5);
  ASSERT_EQ(late->zones().size(), 1u);
  EXPECT_EQ(late->zones()[0].name, "vault");
  EXPECT_EQ(Reach(s, "reach/r2/0-4")->zones().size(), 2u);
}

// `what`: a phrase of the message, for the loader's own rules; empty for a
// rule of the spec (ReachSetSpec::Validate), whose wording is its own.
struct ReachRejection {
  const char* label;
  std::string observation;
  std::string field, what;
};

TEST(ScenarioReachSets, BadValuesAreRejectedWithTheFieldPath) {
  const std::string both = "{distance: 1, checkpoints: [start, goal], ";
  const std::vector<ReachRejection> cases = {
      {"ZeroMargin", both + "enforce: {margin: 0}}",
       "observation.enforce.margin", "> 0"},
      {"NanMargin", both + "enforce: {margin: .nan}}",
       "observation.enforce.margin", "finite"},
      {"UnknownKey", both + "enforce: {margn: 1}}", "observation.enforce.margn",
       "did you mean 'margin'"},
      {"NotAMap", both + "enforce: true}", "observation.enforce", "mapping"},
      {"UnknownZone", both + "enforce: {zones: [rock]}}",
       "observation.enforce.zones[0]", "'rock' is not a protected zone"},
      {"RepeatedZone", both + "enforce: {zones: [pool, pool]}}",
       "observation.enforce.zones[1]", "given twice"},
      {"NoZones", both + "enforce: {zones: []}}", "observation.enforce.zones",
       "at least one"},
      // Without a value the key read as absent: no reach sets, silently.
      {"NullEnforce", both + "enforce: null}", "observation.enforce",
       "got no value"},
      {"EmptyEnforce", both + "enforce: }", "observation.enforce",
       "enforce: {} for the defaults"},
      {"NullReach", both + "reach: ~}", "observation.reach", "got no value"},
      {"OpenGaps", "{distance: 1, checkpoints: [start], enforce: {}}",
       "observation.enforce", "needs checkpoints [start, goal]"},
      {"UnknownAgent", both + "reach: [{agent: r9, from: 0, to: 4}]}",
       "observation.reach[0].agent", "unknown agent 'r9'"},
      {"MissingTo", both + "reach: [{agent: r1, from: 0}]}",
       "observation.reach[0].to", "missing"},
      {"StepBeyondHorizon", both + "reach: [{agent: r1, from: 0, to: 11}]}",
       "observation.reach[0].to", "0..10"},
      {"NotScheduled", both + "reach: [{agent: r1, from: 0, to: 6}]}",
       "observation.reach[0].to", "not a scheduled observation of 'r1'"},
      {"WindowNotScheduled", both + "reach: [{agent: r1, from: 4, to: 7}]}",
       "observation.reach[0].to", "scheduled: 0, 4, 10"},
      {"Backwards", both + "reach: [{agent: r1, from: 4, to: 0}]}",
       "observation.reach[0].to", ""},
      {"EmptyGap", both + "reach: [{agent: r1, from: 4, to: 4}]}",
       "observation.reach[0].to", ""},
      {"EntryMargin",
       both + "reach: [{agent: r1, from: 0, to: 4, margin: "
              "-1}]}",
       "observation.reach[0].margin", "> 0"},
      {"EntryUnknownKey",
       both + "reach: [{agent: r1, from: 0, to: 4, zone: "
              "[vault]}]}",
       "observation.reach[0].zone", "did you mean 'zones'"},
      {"DuplicateName",
       both + "reach: [{name: x, agent: r1, from: 0, to: 4}, {name: x, agent: "
              "r2, from: 0, to: 4}]}",
       "observation.reach[1].name", "x"},
  };
  for (const ReachRejection& c : cases) {
    SCOPED_TRACE(c.label);
    try {
      ParseScenario(Secured(c.observation), "dir/s.yaml");
      ADD_FAILURE() << "accepted: " << c.observation;
    } catch (const ScenarioError& error) {
      const std::string message = error.what();
      EXPECT_EQ(error.kind(), ScenarioError::Kind::kBadData);
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      // file:line:col: field: what
      EXPECT_TRUE(std::regex_search(
          message, std::regex("^dir/s\\.yaml:[0-9]+:[0-9]+: ")))
          << message;
      EXPECT_NE(message.find(": " + c.field + ": "), std::string::npos)
          << message;
      if (!c.what.empty()) {
        EXPECT_NE(message.find(c.what), std::string::npos) << message;
      }
    }
  }
}

// A meeting named like the reach set of a gap: enforce used to skip the
// name as if the gap were guarded, leaving r1's gap 0-4 unconstrained.
TEST(ScenarioReachSets, EnforceRejectsItsNameTakenByAnotherConstraint) {
  const std::string scenario = Plus(
      "obstacles:\n"
      "  - {name: vault, box: {min: [1, 3], max: [2, 4]}, protected: true}\n"
      "meetings:\n"
      "  - {name: enforce/r1/0-4, agents: [r1, r2], window: [4, 4], "
      "distance: 0.8}\n"
      "observation: {distance: 1, checkpoints: [start, goal], enforce: {}}\n");
  try {
    const Scenario s = ParseScenario(scenario, "s.yaml");
    ADD_FAILURE() << "accepted; reach sets: " << ReachNames(s).size();
  } catch (const ScenarioError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(": observation.enforce: "), std::string::npos)
        << message;
    EXPECT_NE(message.find("'enforce/r1/0-4'"), std::string::npos) << message;
    EXPECT_NE(message.find("type 'meeting'"), std::string::npos) << message;
  }
}

// Loading applies enforce once; a second AddScheduledReachSets with the
// same prefix finds every gap guarded and adds nothing.
TEST(ScenarioReachSets, EnforceTwiceAddsNothing) {
  Scenario s = ParseScenario(
      Secured("{distance: 1, checkpoints: [start, goal], enforce: {}}"),
      "s.yaml");
  const size_t before = ReachNames(s).size();
  ASSERT_EQ(before, 4u);
  EXPECT_TRUE(AddScheduledReachSets(&s.problem, *s.observation,
                                    s.protected_zones, 0.05,
                                    s.solver.feasibility_tolerance, "enforce")
                  .empty());
  EXPECT_EQ(ReachNames(s).size(), before);
}

TEST(ScenarioReachSets, NeedProtectedZones) {
  for (const char* field : {"enforce: {}", "reach: []"}) {
    try {
      ParseScenario(Plus(std::string("observation: {distance: 1, "
                                     "checkpoints: [start, goal], ") +
                         field + "}\n"),
                    "s.yaml");
      ADD_FAILURE() << "accepted " << field;
    } catch (const ScenarioError& error) {
      EXPECT_NE(std::string(error.what()).find("no obstacle is protected"),
                std::string::npos)
          << error.what();
    }
  }
}

}  // namespace
}  // namespace vigil

// Every kind of bad scenario is rejected with one line naming the file, the
// field path and what was expected.
#include <gtest/gtest.h>

#include <string>

#include "io_test_util.h"
#include "vigil/scenario.h"

namespace vigil {
namespace {

using testing::Plus;
using testing::With;

struct Case {
  const char* label;
  std::string text;
  std::string field;  // expected in the message after the location
  std::string what;   // expected somewhere in the message
};

std::vector<Case> Cases() {
  return {
      {"UnknownTopKey", Plus("horizn: 3\n"), "horizn",
       "did you mean 'horizon'"},
      {"UnknownAgentKey", With("start: [5, 0]", "strat: [5, 0]"),
       "agents[1].strat", "unknown key"},
      {"UnknownObstacleKey",
       Plus("obstacles: [{box: {min: [1, 1], max: [2, 2]}, margn: 1}]\n"),
       "obstacles[0].margn", "did you mean 'margin'"},
      {"UnknownSolverKey", Plus("solver: {max_iteration: 3}\n"),
       "solver.max_iteration", "did you mean 'max_iterations'"},
      {"UnknownMapKey",
       Plus("map: {grid: {min: [0, 0], max: [1, 1], spacing: 1}, sigmaa: 1}\n"),
       "map.sigmaa", "unknown key"},
      {"DuplicateKey", Plus("horizon: 12\n"), "horizon", "given twice"},
      {"UnknownMeetingAgent",
       Plus("meetings: [{agents: [r1, r9], window: [1, 2], distance: 0.1}]\n"),
       "meetings[0].agents[1]", "unknown agent 'r9' (agents: r1, r2)"},
      {"UnknownWaypointAgent",
       Plus("waypoints: [{point: [1, 1], radius: 1, agent: bob}]\n"),
       "waypoints[0].agent", "unknown agent 'bob'"},
      {"WindowPastHorizon",
       Plus("waypoints: [{point: [1, 1], radius: 1, window: [0, 11]}]\n"),
       "waypoints[0].window", "<= horizon (10)"},
      {"WindowNegative",
       Plus("meetings: [{agents: [r1, r2], window: [-1, 3], distance: 1}]\n"),
       "meetings[0].window", "0 <= first"},
      {"WindowReversed",
       Plus("meetings: [{agents: [r1, r2], window: [5, 3], distance: 1}]\n"),
       "meetings[0].window", "first <= last"},
      {"WindowShape",
       Plus("waypoints: [{point: [1, 1], radius: 1, window: [1, 2, 3]}]\n"),
       "waypoints[0].window", "[first, last]"},
      {"StartDimension", With("start: [0, 0]", "start: [0, 0, 0]"),
       "agents[0].start", "expected 2 numbers, got 3"},
      {"WaypointDimension", Plus("waypoints: [{point: [1], radius: 1}]\n"),
       "waypoints[0].point", "expected 2 numbers, got 1"},
      {"BadDimension", With("dimension: 2", "dimension: 4"), "dimension",
       "expected 2 or 3"},
      {"NanCoordinate", With("start: [0, 0]", "start: [.nan, 0]"),
       "agents[0].start[0]", "finite"},
      {"InfiniteMaxStep", With("max_step: 1.5", "max_step: .inf"), "max_step",
       "finite"},
      {"ZeroMaxStep", With("max_step: 1.5", "max_step: 0"), "max_step", "> 0"},
      {"NotANumber", With("max_step: 1.5", "max_step: fast"), "max_step",
       "expected a number, got 'fast'"},
      {"FractionalHorizon", With("horizon: 10", "horizon: 10.5"), "horizon",
       "integer"},
      {"ZeroHorizon", With("horizon: 10", "horizon: 0"), "horizon", ">= 1"},
      {"NonConvexPolygon",
       Plus("obstacles: [{polygon: [[1, 1], [4, 1], [2, 2], [4, 4], [1, "
            "4]]}]\n"),
       "obstacles[0].polygon", ""},
      {"PolygonIn3d",
       With("dimension: 2", "dimension: 3") + "",  // replaced below
       "", ""},
      {"TwoShapes",
       Plus("obstacles: [{box: {min: [1, 1], max: [2, 2]}, polygon: [[1, 1], "
            "[2, 1], [2, 2]]}]\n"),
       "obstacles[0]", "exactly one of box, polygon, halfspaces"},
      {"EmptyBox", Plus("obstacles: [{box: {min: [2, 1], max: [2, 2]}}]\n"),
       "obstacles[0].box", "below max"},
      {"ZeroNormal",
       Plus("obstacles: [{halfspaces: [{normal: [0, 0], offset: 1}]}]\n"),
       "obstacles[0].halfspaces[0].normal", "zero"},
      {"StartInZone",
       Plus("obstacles: [{name: rock, box: {min: [-1, -1], max: [1, 1]}}]\n"),
       "agents[0].start", "inside obstacle 'rock'"},
      {"GoalInZoneMargin",
       Plus("obstacles: [{box: {min: [5.05, 5.05], max: [6, 6]}, margin: "
            "0.1}]\n"),
       "agents[0].goal", "margin included"},
      {"GoalOutsideBounds", Plus("bounds: {min: [0, 0], max: [4, 4]}\n"),
       "agents[0].goal", "outside bounds"},
      {"BoundsReversed", Plus("bounds: {min: [0, 9], max: [9, 0]}\n"),
       "bounds.max", "max = [9, 0]"},
      {"WaypointInsideZone",
       Plus("obstacles: [{name: pit, box: {min: [1, 1], max: [3, 3]}, margin: "
            "0.2}]\nwaypoints: [{point: [2, 2], radius: 1.1}]\n"),
       "waypoints[0].point", "cannot be reached"},
      {"NegativeRadius", Plus("waypoints: [{point: [1, 1], radius: -0.5}]\n"),
       "waypoints[0].radius", ">= 0"},
      {"NegativeMeetingDistance",
       Plus("meetings: [{agents: [r1, r2], distance: -1}]\n"),
       "meetings[0].distance", ">= 0"},
      {"NegativeMargin",
       Plus("obstacles: [{box: {min: [1, 3], max: [2, 4]}, margin: -1}]\n"),
       "obstacles[0].margin", ">= 0"},
      {"ZeroSeparation", Plus("separation: 0\n"), "separation", "> 0"},
      {"DuplicateAgent", With("name: r2", "name: r1"), "agents[1].name",
       "used twice"},
      {"DuplicateConstraintName",
       Plus("obstacles: [{name: x, box: {min: [1, 3], max: [2, 4]}}]\n"
            "waypoints: [{name: x, point: [1, 1], radius: 1}]\n"),
       "waypoints[0].name", "used twice"},
      {"MeetingWithItself",
       Plus("meetings: [{agents: [r1, r1], distance: 1}]\n"),
       "meetings[0].agents", "cannot meet itself"},
      {"MeetingOneAgent", Plus("meetings: [{agents: [r1], distance: 1}]\n"),
       "meetings[0].agents", "expected two agent names"},
      {"WrongFormat", With("vigil-scenario/1", "vigil-scenario/2"), "format",
       "expected 'vigil-scenario/1'"},
      {"MissingFormat", With("format: vigil-scenario/1\n", ""), "format",
       "missing"},
      {"MissingAgents", With("agents:", "agentz:"), "agentz", "unknown key"},
      {"NoAgents",
       With("agents:\n  - {name: r1, start: [0, 0], goal: [5, 5]}\n"
            "  - {name: r2, start: [5, 0]}\n",
            "agents: []\n"),
       "agents", "at least one"},
      {"AgentWithoutStart", With("{name: r2, start: [5, 0]}", "{name: r2}"),
       "agents[1].start", "missing"},
      {"AgentsNotAList",
       With("agents:\n  - {name: r1, start: [0, 0], goal: "
            "[5, 5]}\n  - {name: r2, start: [5, 0]}\n",
            "agents: r1\n"),
       "agents", "expected a list"},
      {"MapTwoSources",
       Plus("map: {grid: {min: [0, 0], max: [1, 1], spacing: 1}, locations: "
            "[[0, 0]]}\n"),
       "map", "exactly one of grid, locations"},
      {"MapBadFusion", Plus("map: {locations: [[0, 0]], fusion: average}\n"),
       "map.fusion", "joint or per_agent"},
      {"MapGridDimension",
       Plus("map: {grid: {min: [0, 0, 0], max: [1, 1], spacing: 1}}\n"),
       "map.grid.min", "expected 2 numbers"},
      {"MapNegativeSigma", Plus("map: {locations: [[0, 0]], sigma: -1}\n"),
       "map.sigma", "> 0"},
      {"MapBadBoolean",
       Plus("map: {locations: [[0, 0]], measure_start: maybe}\n"),
       "map.measure_start", "true or false"},
      {"SolverInvalidValue",
       Plus("solver: {polish: true, max_iterations: 0}\n"),
       "solver.max_iterations", "max_iterations"},
      {"SolverWrongType", Plus("solver: {max_iterations: many}\n"),
       "solver.max_iterations", "integer"},
      {"SolverWrongBool", Plus("solver: {polish: 3}\n"), "solver.polish",
       "true or false"},
      {"InitialUnknownKey", Plus("initial: {plan: a.json, iterations: 3}\n"),
       "initial.iterations", "unknown key"},
      {"NegativeDt", Plus("dt: -1\n"), "dt", "> 0"},
      {"NotAMapping", "- just\n- a list\n", "", "expected a mapping"},
      {"ObservationNegativeDistance", Plus("observation: {distance: -1}\n"),
       "observation.distance", "> 0"},
      {"ObservationZeroDistance", Plus("observation: {distance: 0}\n"),
       "observation.distance", "> 0"},
      {"ObservationNanDistance", Plus("observation: {distance: .nan}\n"),
       "observation.distance", "finite"},
      {"ObservationWithoutDistance",
       Plus("observation: {checkpoints: [start]}\n"), "observation.distance",
       "missing"},
      {"ObservationUnknownKey",
       Plus("observation: {distance: 1, checkpoint: [start]}\n"),
       "observation.checkpoint", "did you mean 'checkpoints'"},
      {"ObservationNotAMapping", Plus("observation: 2\n"), "observation",
       "expected a mapping"},
      {"UnknownCheckpoint",
       Plus("observation: {distance: 1, checkpoints: [start, end]}\n"),
       "observation.checkpoints[1]", "expected start or goal, got 'end'"},
      {"RepeatedCheckpoint",
       Plus("observation: {distance: 1, checkpoints: [goal, goal]}\n"),
       "observation.checkpoints[1]", "'goal' is given twice"},
      {"CheckpointsNotAList",
       Plus("observation: {distance: 1, checkpoints: start}\n"),
       "observation.checkpoints", "expected a list"},
      {"ObservationWithinSeparation",
       Plus("separation: 0.5\nobservation: {distance: 0.5}\n"),
       "observation.distance", "must exceed the separation (0.5)"},
      {"ProtectedWithoutObservation",
       Plus("obstacles: [{name: vault, box: {min: [1, 3], max: [2, 4]}, "
            "protected: true}]\n"),
       "obstacles[0].protected", "need an observation model"},
      {"ProtectedNotBoolean",
       Plus("observation: {distance: 1}\nobstacles: [{box: {min: [1, 3], "
            "max: [2, 4]}, protected: maybe}]\n"),
       "obstacles[0].protected", "true or false"},
      {"ProtectedWaypoint",
       Plus("observation: {distance: 1}\nwaypoints: [{point: [1, 1], "
            "radius: 1, protected: true}]\n"),
       "waypoints[0].protected", "only obstacles can be protected"},
      {"ProtectedMeeting",
       Plus("meetings: [{agents: [r1, r2], distance: 1, protected: true}]\n"),
       "meetings[0].protected", "only obstacles can be protected"},
      {"ProtectedAgent",
       With("{name: r2, start: [5, 0]}",
            "{name: r2, start: [5, 0], protected: true}"),
       "agents[1].protected", "only obstacles can be protected"},
      {"ProtectedBounds",
       Plus("bounds: {min: [-1, -1], max: [9, 9], protected: true}\n"),
       "bounds.protected", "only obstacles can be protected"},
  };
}

class Rejection : public ::testing::TestWithParam<Case> {};

TEST_P(Rejection, OneLineNamingFileAndField) {
  Case c = GetParam();
  if (std::string(c.label) == "PolygonIn3d") {
    c.text = R"(format: vigil-scenario/1
dimension: 3
horizon: 4
max_step: 1
agents: [{name: a, start: [0, 0, 0]}]
obstacles: [{polygon: [[1, 1], [2, 1], [2, 2]]}]
)";
    c.field = "obstacles[0].polygon";
    c.what = "dimension 2";
  }
  try {
    ParseScenario(c.text, "dir/s.yaml");
    FAIL() << "accepted:\n" << c.text;
  } catch (const ScenarioError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.kind(), ScenarioError::Kind::kBadData);
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.rfind("dir/s.yaml:", 0), 0u) << message;
    if (!c.field.empty()) {
      EXPECT_NE(message.find(": " + c.field + ": "), std::string::npos)
          << message;
    }
    EXPECT_NE(message.find(c.what), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(ScenarioLoader, Rejection,
                         ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.label;
                         });

TEST(ScenarioLoader, MessagesGiveTheLineOfTheField) {
  const std::string text =
      Plus("meetings:\n  - {agents: [r1, r9], distance: 0.1}\n");
  try {
    ParseScenario(text, "s.yaml");
    FAIL();
  } catch (const ScenarioError& error) {
    // Line 10, column 19: the r9 of the meeting line.
    EXPECT_EQ(std::string(error.what()).rfind("s.yaml:10:19: ", 0), 0u)
        << error.what();
  }
}

TEST(ScenarioLoader, YamlSyntaxErrorGivesTheLine) {
  const std::string text = Plus("waypoints: [{point: [1, 1], radius: 1}\n");
  try {
    ParseScenario(text, "s.yaml");
    FAIL();
  } catch (const ScenarioError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
    EXPECT_EQ(message.rfind("s.yaml:", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    // The unclosed list of line 9 is reported on line 9 or 10.
    EXPECT_TRUE(message.rfind("s.yaml:9:", 0) == 0 ||
                message.rfind("s.yaml:10:", 0) == 0)
        << message;
  }
}

TEST(ScenarioLoader, MessagesEscapeControlsQuotedFromTheFile) {
  // A name carrying C1 CSI (U+009B, UTF-8 c2 9b), ESC and a tab: the message
  // quotes it escaped, so the terminal sees text, not control sequences.
  const std::string text = Plus(
      "meetings: [{agents: [r1, \"r\xc2\x9b"
      "2J\\e[1m\\t\"], distance: 0.1}]\n");
  try {
    ParseScenario(text, "s.yaml");
    FAIL();
  } catch (const ScenarioError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("'r\\u009b2J\\x1b[1m\\t'"), std::string::npos)
        << message;
    for (const char c : message) {
      const auto byte = static_cast<unsigned char>(c);
      EXPECT_TRUE(byte >= 0x20 && byte != 0x7f && byte != 0x9b) << message;
    }
  }
}

TEST(ScenarioLoader, EmptyFileIsRejected) {
  EXPECT_THROW(ParseScenario("", "e.yaml"), ScenarioError);
  EXPECT_THROW(ParseScenario("# only a comment\n", "e.yaml"), ScenarioError);
}

}  // namespace
}  // namespace vigil

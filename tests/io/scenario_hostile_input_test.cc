// Hostile scenario text: every case is rejected by the loader with one line
// naming the field path, never read as something else.  Classes: the null
// rule (an explicit null or empty value is an error, never an absent
// field), numbers (plain decimal only: no octal, hex or quoted numbers),
// text (well-formed UTF-8 without control characters), sizes (limits and
// memory checked before allocation), and the file itself.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "io_test_util.h"
#include "vigil/memory_estimate.h"
#include "vigil/scenario.h"

namespace vigil {
namespace {

using testing::kBaseScenario;

using testing::Plus;
using testing::With;

struct Case {
  const char* label;
  std::string text;
  std::string field;  // the path the message must name
};

std::vector<Case> NullCases() {
  std::vector<Case> cases = {
      {"SeparationEmpty", Plus("separation:\n"), "separation"},
      {"SeparationNull", Plus("separation: null\n"), "separation"},
      {"SeparationTilde", Plus("separation: ~\n"), "separation"},
      {"BoundsEmpty", Plus("bounds:\n"), "bounds"},
      {"ObstaclesEmpty", Plus("obstacles:\n"), "obstacles"},
      {"WaypointsEmpty", Plus("waypoints:\n"), "waypoints"},
      {"MeetingsEmpty", Plus("meetings:\n"), "meetings"},
      {"MapEmpty", Plus("map:\n"), "map"},
      {"ObservationEmpty", Plus("observation:\n"), "observation"},
      {"InitialEmpty", Plus("initial:\n"), "initial"},
      {"SolverEmpty", Plus("solver:\n"), "solver"},
      {"DtEmpty", Plus("dt:\n"), "dt"},
      {"DescriptionNull", Plus("description: ~\n"), "description"},
      {"GoalEmpty", With("goal: [5, 5]", "goal: "), "agents[0].goal"},
      {"GoalNull", With("goal: [5, 5]", "goal: null"), "agents[0].goal"},
      {"AgentMaxStepNull", With("start: [5, 0]", "start: [5, 0], max_step: ~"),
       "agents[1].max_step"},
      {"WaypointAgentEmpty",
       Plus("waypoints: [{point: [1, 1], radius: 1, agent: }]\n"),
       "waypoints[0].agent"},
      {"WaypointWindowNull",
       Plus("waypoints: [{point: [1, 1], radius: 1, window: ~}]\n"),
       "waypoints[0].window"},
      {"ObstacleMarginNull",
       Plus("obstacles: [{box: {min: [1, 1], max: [2, 2]}, margin: ~}]\n"),
       "obstacles[0].margin"},
      {"ObstacleSegmentsNull",
       Plus("obstacles: [{box: {min: [1, 1], max: [2, 2]}, segments: ~}]\n"),
       "obstacles[0].segments"},
      {"MapSigmaNull", Plus("map: {locations: [[1, 1]], sigma: ~}\n"),
       "map.sigma"},
      {"SolverFieldNull", Plus("solver: {max_iterations: ~}\n"),
       "solver.max_iterations"},
      {"MeetingWindowNull",
       Plus("meetings: [{agents: [r1, r2], window: ~, distance: 1}]\n"),
       "meetings[0].window"},
      {"RequiredButNull", With("max_step: 1.5", "max_step:"), "max_step"},
  };
  return cases;
}

std::vector<Case> NumberCases() {
  return {
      {"OctalInteger", With("horizon: 10", "horizon: 010"), "horizon"},
      {"OctalNumber", With("max_step: 1.5", "max_step: 010"), "max_step"},
      {"OctalInAPoint", With("start: [5, 0]", "start: [05, 0]"),
       "agents[1].start[0]"},
      {"HexInteger", With("horizon: 10", "horizon: 0xa"), "horizon"},
      {"Yaml12Octal", With("horizon: 10", "horizon: 0o12"), "horizon"},
      {"QuotedInteger", With("horizon: 10", "horizon: \"10\""), "horizon"},
      {"QuotedNumber", With("max_step: 1.5", "max_step: '1.5'"), "max_step"},
      {"QuotedInAPoint", With("start: [5, 0]", "start: [\"5\", 0]"),
       "agents[1].start[0]"},
      {"QuotedBoolean", Plus("solver: {polish: \"true\"}\n"), "solver.polish"},
      {"Underscores", With("horizon: 10", "horizon: 1_0"), "horizon"},
      {"IntegerOverflow", With("horizon: 10", "horizon: 4294967306"),
       "horizon"},
      {"NumberOverflow", With("max_step: 1.5", "max_step: 1e400"), "max_step"},
  };
}

std::vector<Case> TextCases() {
  return {
      {"Latin1Name", With("name: r1", "name: \"r\xe9\""), "agents[0].name"},
      {"ByteFFName", With("name: r1", "name: r\xff"), "agents[0].name"},
      {"OverlongName", With("name: r1", "name: r\xc0\xaf"), "agents[0].name"},
      {"ControlInName", With("name: r1", "name: \"r\\x01\""), "agents[0].name"},
      {"EscapeInName", With("name: r1", "name: \"r\\e[31m\""),
       "agents[0].name"},
      {"C1InName", With("name: r1", "name: \"r\\x9b31m\""), "agents[0].name"},
      {"NewlineInName", With("name: r1", "name: \"r\\n1\""), "agents[0].name"},
      {"RightToLeftOverrideInName", With("name: r1", "name: \"r\\u202e1\""),
       "agents[0].name"},
      {"IsolateInDescription", Plus("description: \"a\\u2066b\"\n"),
       "description"},
      {"NameOverTheLengthCap",
       With("name: r1", "name: r" + std::string(256, 'x')), "agents[0].name"},
      {"EscapeInDescription", Plus("description: \"a\\eb\"\n"), "description"},
      {"EscapeInObstacleName",
       Plus("obstacles: [{name: \"z\\x07\", box: {min: [1, 1], max: [2, "
            "2]}}]\n"),
       "obstacles[0].name"},
  };
}

// The format has no tags: a tag would change a value's type (`!!str 5` is
// text, `!!float 5` a real), so a reader that ignored it would read another
// value than the one written.
std::vector<Case> TagCases() {
  return {
      {"StrTagOnAnInteger", With("horizon: 10", "horizon: !!str 10"),
       "horizon"},
      {"FloatTagOnAnInteger", With("horizon: 10", "horizon: !!float 10"),
       "horizon"},
      {"IntTagOnAQuotedInteger", With("horizon: 10", "horizon: !!int \"10\""),
       "horizon"},
      {"StrTagOnANumber", Plus("separation: !!str 0.5\n"), "separation"},
      {"LocalTagOnANumber", Plus("separation: !x 0.5\n"), "separation"},
      {"TagOnAPointCoordinate", With("start: [5, 0]", "start: [!!str 5, 0]"),
       "agents[1].start[0]"},
      {"TagOnAName", With("name: r1", "name: !!binary cjE="), "agents[0].name"},
      {"TagOnABoolean", Plus("solver: {polish: !!str true}\n"),
       "solver.polish"},
      {"SetTagOnAMapping", Plus("bounds: !!set {min: [0, 0], max: [9, 9]}\n"),
       "bounds"},
      {"TagOnAList", With("start: [5, 0]", "start: !!seq [5, 0]"),
       "agents[1].start"},
  };
}

std::vector<Case> SizeCases() {
  std::string many_agents = With("horizon: 10", "horizon: 1000000");
  for (int a = 0; a < 100; ++a) {
    many_agents += "  - {name: x" + std::to_string(a) + ", start: [0, 0]}\n";
  }
  return {
      {"HugeHorizon", With("horizon: 10", "horizon: 1000000000"), "horizon"},
      {"TooManyPositions", many_agents, "horizon"},
      {"DtTimesHorizonOverflows", Plus("dt: 1e308\n"), "dt"},
      {"SigmaSquareUnderflows",
       Plus("map: {locations: [[1, 1]], sigma: 1e-160}\n"), "map.sigma"},
      {"EmptyHalfspaces",
       Plus("obstacles: [{halfspaces: [{normal: [1, 0], offset: 1}, "
            "{normal: [-1, 0], offset: -2}]}]\n"),
       "obstacles[0].halfspaces"},
      {"FlatHalfspaces",
       Plus("obstacles: [{halfspaces: [{normal: [1, 0], offset: 1}, "
            "{normal: [-1, 0], offset: -1}]}]\n"),
       "obstacles[0].halfspaces"},
      {"TooManyThreads", Plus("solver: {num_threads: 10000}\n"),
       "solver.num_threads"},
      {"StartsCloserThanSeparation",
       With("start: [5, 0]", "start: [0.5, 0]") + "separation: 1\n",
       "separation"},
      {"GoalsCloserThanSeparation",
       With("start: [5, 0]}", "start: [5, 0], goal: [5, 5.5]}") +
           "separation: 1\n",
       "separation"},
  };
}

class Hostile : public ::testing::TestWithParam<Case> {};

TEST_P(Hostile, RejectedNamingTheField) {
  const Case& c = GetParam();
  try {
    ParseScenario(c.text, "s.yaml");
    FAIL() << "accepted:\n" << c.text;
  } catch (const ScenarioError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.kind(), ScenarioError::Kind::kBadData);
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.find('\x1b'), std::string::npos) << message;
    EXPECT_NE(message.find(": " + c.field + ": "), std::string::npos)
        << message;
  }
}

std::string Label(const ::testing::TestParamInfo<Case>& info) {
  return info.param.label;
}

INSTANTIATE_TEST_SUITE_P(NullRule, Hostile, ::testing::ValuesIn(NullCases()),
                         Label);
INSTANTIATE_TEST_SUITE_P(Numbers, Hostile, ::testing::ValuesIn(NumberCases()),
                         Label);
INSTANTIATE_TEST_SUITE_P(Text, Hostile, ::testing::ValuesIn(TextCases()),
                         Label);
INSTANTIATE_TEST_SUITE_P(Tags, Hostile, ::testing::ValuesIn(TagCases()), Label);
INSTANTIATE_TEST_SUITE_P(Sizes, Hostile, ::testing::ValuesIn(SizeCases()),
                         Label);

// What the rules still accept: the documented forms.
TEST(HostileInput, DocumentedFormsStillLoad) {
  for (const std::string& text :
       {Plus("separation: 1\n"), Plus("obstacles: []\n"),
        Plus("obstacles: [{halfspaces: [{normal: [1, 0], offset: 2}, "
             "{normal: [-1, 0], offset: -1}]}]\n"),  // a strip 1 < x < 2
        With("max_step: 1.5", "max_step: 0.5e1"),
        With("max_step: 1.5", "max_step: +1.5"),
        Plus("description: \"two\\nlines\\tand a tab\"\n"),
        With("name: r1", "name: \"r\xc3\xa9\""),  // UTF-8 é
        With("start: [5, 0]", "start: [1, 0]") + "separation: 1\n"}) {
    EXPECT_NO_THROW(ParseScenario(text, "s.yaml")) << text;
  }
}

TEST(HostileInput, NullSaysItIsNullNotMissing) {
  try {
    ParseScenario(With("max_step: 1.5", "max_step:"), "s.yaml");
    FAIL();
  } catch (const ScenarioError& error) {
    EXPECT_EQ(std::string(error.what()).find("missing"), std::string::npos)
        << error.what();
  }
}

// The check that starts and goals keep the separation hashes points into
// cells of the separation's size: with a subnormal separation every cell
// index overflows (undefined behaviour, caught by UBSan in CI).
TEST(HostileInput, ASubnormalSeparationIsHandled) {
  const Scenario scenario =
      ParseScenario(Plus("separation: 5e-324\n"), "s.yaml");
  EXPECT_EQ(scenario.problem.num_agents(), 2);
}

TEST(HostileInput, ASecondDocumentIsRejected) {
  EXPECT_THROW(ParseScenario(Plus("---\nhorizon: 3\n"), "s.yaml"),
               ScenarioError);
}

TEST(HostileInput, JsonScenariosHaveNoTrailingCommas) {
  const std::string json =
      R"({"format": "vigil-scenario/1", "dimension": 2, "horizon": 4,
          "max_step": 1, "agents": [{"name": "a", "start": [0, 0]}]})";
  EXPECT_NO_THROW(ParseScenario(json, "s.json"));
  for (const std::string& text :
       {std::string(R"({"format": "vigil-scenario/1", "dimension": 2, )"
                    R"("horizon": 4, "max_step": 1, "agents": [{"name": )"
                    R"("a", "start": [0, 0],}]})"),
        std::string(R"({"format": "vigil-scenario/1", "dimension": 2, )"
                    R"("horizon": 4, "max_step": 1, "agents": [{"name": )"
                    R"("a", "start": [0, 0, ]}]})")}) {
    EXPECT_THROW(ParseScenario(text, "s.json"), ScenarioError) << text;
  }
}

TEST(HostileInput, DeepNestingIsRejectedBeforeParsing) {
  const std::string deep = std::string(kBaseScenario) +
                           "description: " + std::string(100000, '[') +
                           std::string(100000, ']');
  EXPECT_THROW(ParseScenario(deep, "s.yaml"), ScenarioError);
}

TEST(HostileInput, QuotedLiteralsAreCut) {
  const std::string literal(1 << 20, 'x');
  try {
    ParseScenario(With("max_step: 1.5", "max_step: " + literal), "s.yaml");
    FAIL();
  } catch (const ScenarioError& error) {
    EXPECT_LT(std::string(error.what()).size(), 1000u);
  }
  try {
    ParseScenario(std::string(kBaseScenario) + "\"" + literal, "s.yaml");
    FAIL();
  } catch (const ScenarioError& error) {
    EXPECT_LT(std::string(error.what()).size(), 1000u);
  }
}

// Memory: refused from the sizes, before the agents or the map are built
// (kMemoryLimit, exit 69 in the command).
TEST(HostileInput, MemoryLimitIsCheckedFromTheSizes) {
  LoadOptions tight;
  tight.max_memory_bytes = 1e6;
  const std::string long_horizon = With("horizon: 10", "horizon: 100000");
  try {
    ParseScenario(long_horizon, "s.yaml", tight);
    FAIL();
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.kind(), ScenarioError::Kind::kMemoryLimit);
    EXPECT_NE(std::string(error.what()).find(": horizon: "), std::string::npos);
  }
  EXPECT_NO_THROW(ParseScenario(long_horizon, "s.yaml"));  // the machine's

  // solver.max_memory_bytes of the file is the limit when none is given.
  EXPECT_THROW(ParseScenario(long_horizon + "solver: {max_memory_bytes: 1e6}\n",
                             "s.yaml"),
               ScenarioError);

  LoadOptions gigabyte;
  gigabyte.max_memory_bytes = 1e9;
  const std::string grid =
      Plus("map: {grid: {min: [0, 0], max: [9999, 9999], spacing: 1}}\n");
  try {
    ParseScenario(grid, "s.yaml", gigabyte);
    FAIL();
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.kind(), ScenarioError::Kind::kMemoryLimit);
    EXPECT_NE(std::string(error.what()).find(": map.grid: "),
              std::string::npos);
  }
  EXPECT_GT(MachineMemoryBytes(), 0);
}

// A grid far over the limit is refused in one short line: its point count
// is not spelled out digit by digit.
TEST(HostileInput, AHugeGridCountIsNotSpelledOut) {
  for (const char* grid :
       {"map: {grid: {min: [0, 0], max: [1e9, 1e9], spacing: 1e-9}}\n",
        "map: {grid: {min: [0, 0], max: [1e300, 1e300], spacing: 1e-300}}\n"}) {
    try {
      ParseScenario(Plus(grid), "s.yaml");
      FAIL() << grid;
    } catch (const ScenarioError& error) {
      const std::string message = error.what();
      EXPECT_EQ(error.kind(), ScenarioError::Kind::kBadData);
      EXPECT_NE(message.find(": map.grid: "), std::string::npos) << message;
      int digits = 0, longest = 0;
      for (const char c : message) {
        digits = std::isdigit(static_cast<unsigned char>(c)) ? digits + 1 : 0;
        longest = std::max(longest, digits);
      }
      EXPECT_LE(longest, 17) << message;
      EXPECT_EQ(message.find("inf"), std::string::npos) << message;
    }
  }
}

TEST(HostileInput, MinimumSolveBytesIsBelowTheEstimate) {
  const Scenario s = ParseScenario(
      Plus("map: {grid: {min: [0, 0], max: [5, 5], spacing: 0.5}}\n"),
      "s.yaml");
  const std::int64_t floor = MinimumSolveBytes(
      s.problem.num_agents(), s.problem.horizon(), s.problem.dimension(), 121);
  EXPECT_GT(floor, 0);
  EXPECT_LE(floor, EstimateMemory(s.problem, s.solver).total);
}

// The file: only regular files, within kMaxScenarioFileBytes, and a FIFO
// without a writer does not block.
TEST(HostileInput, OnlyRegularFilesWithinTheCapAreRead) {
  const testing::TempDir dir;
  try {
    LoadScenario(dir.path());
    FAIL();
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.kind(), ScenarioError::Kind::kMissingFile);
  }
  const auto fifo = dir.path() / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(LoadScenario(fifo), ScenarioError);
  // A sparse file just over the cap: refused from its size, not read.
  const auto big = dir.path() / "big.yaml";
  const int fd = ::open(big.c_str(), O_CREAT | O_WRONLY, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ftruncate(fd, static_cast<off_t>(kMaxScenarioFileBytes) + 1), 0);
  ::close(fd);
  try {
    LoadScenario(big);
    FAIL();
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.kind(), ScenarioError::Kind::kBadData);
  }
}

}  // namespace
}  // namespace vigil

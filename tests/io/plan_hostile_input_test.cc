// Hostile plan files: messages that quote the file stay one printable line,
// sizes are checked before anything is allocated, integers do not wrap.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <string>

#include "io_test_util.h"
#include "vigil/plan.h"

namespace vigil {
namespace {

// The message of the PlanError that `text` raises.
std::string PlanMessage(const std::string& text) {
  try {
    PlanFromJson(text, "p.json");
  } catch (const PlanError& error) {
    return error.what();
  }
  return "(loaded)";
}

TEST(PlanIo, MessagesEscapeWhatTheFileQuotes) {
  const std::string message = PlanMessage(
      "{\"format\": \"vigil-plan/1\\nX \\u001b[31m \\u009b2J \\u00e9\", "
      "\"horizon\": 1}");
  EXPECT_EQ(message,
            "p.json: format: expected 'vigil-plan/1', got "
            "'vigil-plan/1\\nX \\x1b[31m \\u009b2J \xc3\xa9'");
}

TEST(PlanIo, HorizonIsCheckedAgainstThePositionsBeforeAllocating) {
  // 2e9 positions would be 32 GB: the short positions list must be the error.
  EXPECT_EQ(PlanMessage("{\"format\": \"vigil-plan/1\", \"horizon\": "
                        "2000000000, \"agents\": [{\"name\": \"a\", "
                        "\"positions\": [[0, 0]]}]}"),
            "p.json: agents[0].positions: expected horizon + 1 = 2000000001 "
            "positions, got 1");
  EXPECT_EQ(PlanMessage("{\"format\": \"vigil-plan/1\", \"horizon\": "
                        "2147483647, \"agents\": [{\"name\": \"a\", "
                        "\"positions\": []}]}"),
            "p.json: agents[0].positions: expected horizon + 1 = 2147483648 "
            "positions, got 0");
}

TEST(PlanIo, IntegersBeyondIntAreRejectedNotWrapped) {
  // 4294967297 = 2^32 + 1 used to read as horizon 1 and load.
  const std::string plan =
      "{\"format\": \"vigil-plan/1\", \"horizon\": 4294967297, \"agents\": "
      "[{\"name\": \"a\", \"positions\": [[0, 0], [1, 1]]}]}";
  EXPECT_EQ(PlanMessage(plan),
            "p.json: horizon: integer 4294967297 is out of range");
  EXPECT_EQ(PlanMessage("{\"format\": \"vigil-plan/1\", \"horizon\": "
                        "-4294967295}"),
            "p.json: horizon: integer -4294967295 is out of range");
}

constexpr char kMinimal[] =
    "{\"format\": \"vigil-plan/1\", \"horizon\": 1, \"agents\": "
    "[{\"name\": \"a\", \"positions\": [[0, 0], [1, 1]]}]";

// Plans, like scenarios, reject fields they do not know: a misspelt field
// is not silently ignored.
TEST(PlanIo, UnknownFieldsAreRejected) {
  EXPECT_EQ(PlanMessage(std::string(kMinimal) + "}"), "(loaded)");
  for (const std::string& text :
       {std::string(kMinimal) + ", \"violatons\": {}}",
        std::string("{\"format\": \"vigil-plan/1\", \"horizon\": 1, "
                    "\"agents\": [{\"name\": \"a\", \"positons\": [], "
                    "\"positions\": [[0, 0], [1, 1]]}]}"),
        std::string(kMinimal) +
            ", \"violations\": {\"worst\": 0, \"wrost_name\": \"x\"}}"}) {
    EXPECT_NE(PlanMessage(text).find("p.json: "), std::string::npos) << text;
    EXPECT_NE(PlanMessage(text), "(loaded)") << text;
  }
}

// JSON leaves a repeated key's meaning open (nlohmann keeps the last one):
// `"agents": [], "agents": [...]` must not read as either, at any depth.
TEST(PlanIo, KeysGivenTwiceAreRejected) {
  for (const std::string& text :
       {std::string("{\"format\": \"vigil-plan/1\", \"horizon\": 5, "
                    "\"horizon\": 1, \"agents\": [{\"name\": \"a\", "
                    "\"positions\": [[0, 0], [1, 1]]}]}"),
        std::string("{\"format\": \"vigil-plan/1\", \"horizon\": 1, "
                    "\"agents\": [{\"name\": \"a\", \"name\": \"b\", "
                    "\"positions\": [[0, 0], [1, 1]]}]}")}) {
    EXPECT_NE(PlanMessage(text).find("p.json: "), std::string::npos) << text;
  }
  // The same key in two objects is no repetition.
  EXPECT_EQ(PlanMessage("{\"format\": \"vigil-plan/1\", \"horizon\": 1, "
                        "\"agents\": [{\"name\": \"a\", \"positions\": "
                        "[[0, 0], [1, 1]]}, {\"name\": \"b\", "
                        "\"positions\": [[0, 1], [1, 2]]}]}"),
            "(loaded)");
}

// Names reach terminals, SVG and CSV: a plan's names have no controls.
TEST(PlanIo, ControlCharactersInNamesAreRejected) {
  for (const char* name : {"a\\u0001", "a\\u001b[31m", "a\\u009b2J"}) {
    const std::string text =
        std::string(
            "{\"format\": \"vigil-plan/1\", \"horizon\": 1, "
            "\"agents\": [{\"name\": \"") +
        name + "\", \"positions\": [[0, 0], [1, 1]]}]}";
    EXPECT_NE(PlanMessage(text).find("agents[0].name"), std::string::npos)
        << text;
  }
}

// violations.worst_name is always written, null when nothing is violated.
TEST(PlanIo, WorstNameIsWrittenWhenNothingIsViolated) {
  Plan plan = PlanFromJson(std::string(kMinimal) + "}", "p.json");
  plan.violations.worst = 0.0;
  plan.violations.worst_name.clear();
  const nlohmann::json json = nlohmann::json::parse(PlanToJson(plan));
  ASSERT_TRUE(json["violations"].contains("worst_name"));
  EXPECT_TRUE(json["violations"]["worst_name"].is_null());
  EXPECT_TRUE(
      PlanFromJson(PlanToJson(plan), "p.json").violations.worst_name.empty());
  plan.violations.worst = 0.5;
  plan.violations.worst_name = "m1";
  EXPECT_EQ(nlohmann::json::parse(PlanToJson(plan))["violations"]["worst_name"],
            "m1");
}

// A name a spreadsheet would run as a formula is written as text.
TEST(PlanCsv, FormulaNamesAreWrittenAsText) {
  Plan plan;
  plan.horizon = 1;
  plan.agent_names = {"=HYPERLINK(\"http://x\")"};
  plan.trajectory = Trajectory(1, 1, 2);
  for (const char* name : {"=1+1", "+1", "-1", "@SUM(A1)", "\tx", "\rx"}) {
    plan.agent_names = {name};
    const std::string csv = PlanToCsv(plan);
    const std::string first = csv.substr(csv.find('\n') + 1);
    const size_t start = first[0] == '"' ? 1 : 0;
    EXPECT_EQ(first[start], '\'') << name;
  }
  plan.agent_names = {"r1"};
  EXPECT_EQ(PlanToCsv(plan).substr(0, 24), "agent,step,t,x,y\nr1,0,0,");
}

TEST(PlanIo, OnlyRegularFilesWithinTheCapAreRead) {
  const testing::TempDir dir;
  try {
    ReadPlan(dir.path());
    FAIL();
  } catch (const PlanError& error) {
    EXPECT_EQ(error.kind(), PlanError::Kind::kMissingFile);
  }
  const auto big = dir.path() / "big.json";
  const int fd = ::open(big.c_str(), O_CREAT | O_WRONLY, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ftruncate(fd, static_cast<off_t>(kMaxPlanFileBytes) + 1), 0);
  ::close(fd);
  try {
    ReadPlan(big);
    FAIL();
  } catch (const PlanError& error) {
    EXPECT_EQ(error.kind(), PlanError::Kind::kBadData);
  }
}

}  // namespace
}  // namespace vigil

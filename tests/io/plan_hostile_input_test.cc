// Hostile plan files: messages that quote the file stay one printable line,
// sizes are checked before anything is allocated, integers do not wrap.
#include <gtest/gtest.h>

#include <string>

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

}  // namespace
}  // namespace vigil

// A number literal that overflows a
// double (1e999) is rejected by PlanFromJson as a PlanError naming the file,
// not let out as nlohmann::json::out_of_range.
#include <gtest/gtest.h>

#include <string>

#include "vigil/plan.h"

namespace vigil {
namespace {

TEST(PlanNumberOverflow, IsAPlanError) {
  const std::string plan =
      R"({"format": "vigil-plan/1", "horizon": 1, "dimension": 2,
          "agents": [{"name": "a", "positions": [[0, 0], [1, 1e999]]}]})";
  try {
    PlanFromJson(plan, "p.json");
    ADD_FAILURE() << "accepted";
  } catch (const PlanError& error) {
    EXPECT_NE(std::string(error.what()).find("p.json"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace vigil

// Non-finite numbers anywhere in the input are rejected with the field's
// path: every number of a scenario that uses every numeric field
// is replaced in turn by .nan, .inf and -.inf; plans get null (JSON's
// stand-in for NaN) and out-of-range literals in their positions; the
// library's own entry points refuse NaN too.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "full_scenario.h"
#include "vigil/plan.h"
#include "vigil/scenario.h"

namespace vigil {
namespace {

using testing::kFullScenario;

// Visits every scalar that reads as a number, with its field path in the
// loader's notation ("agents[0].start[1]").
void ForEachNumber(YAML::Node node, const std::string& path,
                   const std::function<void(YAML::Node, std::string)>& f) {
  if (node.IsMap()) {
    for (auto entry : node) {
      const std::string key = entry.first.Scalar();
      ForEachNumber(entry.second, path.empty() ? key : path + "." + key, f);
    }
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      ForEachNumber(node[i], path + "[" + std::to_string(i) + "]", f);
    }
  } else if (node.IsScalar()) {
    double value = 0.0;
    if (YAML::convert<double>::decode(node, value)) f(node, path);
  }
}

TEST(NonFiniteInput, TheFullScenarioLoads) {
  EXPECT_NO_THROW(ParseScenario(kFullScenario, "full.yaml"));
}

TEST(NonFiniteInput, EveryScenarioNumberIsRejectedWithItsPath) {
  std::vector<std::string> paths;
  ForEachNumber(YAML::Load(kFullScenario), "",
                [&](YAML::Node, std::string path) { paths.push_back(path); });
  ASSERT_GT(paths.size(), 60u);  // the walk found the numbers
  for (size_t i = 0; i < paths.size(); ++i) {
    for (const char* bad : {".nan", ".inf", "-.inf"}) {
      YAML::Node root = YAML::Load(kFullScenario);  // a fresh copy
      size_t seen = 0;
      ForEachNumber(root, "", [&](YAML::Node node, std::string) {
        if (seen++ == i) node = bad;
      });
      YAML::Emitter out;
      out << root;
      try {
        ParseScenario(out.c_str(), "full.yaml");
        ADD_FAILURE() << paths[i] << " = " << bad << " was accepted";
      } catch (const ScenarioError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find(paths[i] + ": "), std::string::npos)
            << paths[i] << " = " << bad << ": " << message;
      }
    }
  }
}

// A plan written by the library, to be damaged.
std::string SmallPlanJson() {
  Problem problem(2, 3, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0), {}});
  return PlanToJson(
      MakePlan("p", 1.0, problem, problem.StraightLine(), nullptr, nullptr));
}

void ExpectPlanRejected(const std::string& json, const std::string& path) {
  try {
    PlanFromJson(json, "p.json");
    ADD_FAILURE() << "accepted: " << json;
  } catch (const PlanError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos)
        << error.what();
  }
}

TEST(NonFiniteInput, PlanPositionsMustBeFinite) {
  const std::string plan = SmallPlanJson();
  ASSERT_NO_THROW(PlanFromJson(plan, "p.json"));
  nlohmann::json damaged = nlohmann::json::parse(plan);
  damaged["agents"][0]["positions"][1][0] = nullptr;
  ExpectPlanRejected(damaged.dump(), "agents[0].positions[1][0]");
  damaged = nlohmann::json::parse(plan);
  damaged["dt"] = nullptr;
  damaged["horizon"] = 3.5;
  ExpectPlanRejected(damaged.dump(), "horizon");
}

TEST(NonFiniteInput, LibraryEntryPointsRefuseNaN) {
  const double nan = std::nan("");
  Problem problem(2, 5, 1.0);
  EXPECT_THROW(problem.AddAgent(
                   {"x", Eigen::Vector2d(nan, 0), Eigen::Vector2d(1, 0), {}}),
               ProblemError);
  EXPECT_THROW(
      problem.AddAgent(
          {"y", Eigen::Vector2d(0, 0), Eigen::Vector2d(1, INFINITY), {}}),
      ProblemError);
  EXPECT_THROW(problem.AddAgent(
                   {"z", Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), nan}),
               ProblemError);
  EXPECT_THROW(Problem(2, 5, nan), ProblemError);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), {}});
  problem.AddAgent({"b", Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 1), {}});
  EXPECT_THROW(problem.AddMeeting("m", 0, 1, {1, 3}, nan), ProblemError);
  EXPECT_THROW(problem.AddWaypoint("w", Eigen::Vector2d(nan, 0), 0.1, {1, 3}),
               ProblemError);
  EXPECT_THROW(problem.AddWaypoint("w", Eigen::Vector2d(0, 0), nan, {1, 3}),
               ProblemError);
  EXPECT_THROW(problem.AddBounds("bounds", Eigen::Vector2d(nan, 0),
                                 Eigen::Vector2d(2, 2)),
               ProblemError);
  EXPECT_THROW(problem.AddSeparation("separation", nan), ProblemError);

  SolverOptions options;
  options.initial_rho = nan;
  EXPECT_NE(options.Validate().find("initial_rho"), std::string::npos);
  options = SolverOptions();
  options.feasibility_tolerance = INFINITY;
  EXPECT_NE(options.Validate().find("feasibility_tolerance"),
            std::string::npos);
}

}  // namespace
}  // namespace vigil

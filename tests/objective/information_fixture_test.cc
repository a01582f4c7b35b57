// Reproduces the information maps and objectives saved by the authors'
// toolbox (per-agent fusion, free waypoints measured, no range).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "vigil/information_objective.h"
#include "vigil/trajectory.h"

namespace vigil {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> FixtureFiles() {
  std::vector<fs::path> files;
  const fs::path dir(VIGIL_FIXTURES_DIR);
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("seed_", 0) == 0 && entry.path().extension() == ".json") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// final_trajectory[agent][t] = [x, y], t = 0..L+1, so T = L + 1.
Trajectory ReadTrajectory(const nlohmann::json& rows) {
  const int agents = static_cast<int>(rows.size());
  const int horizon = static_cast<int>(rows[0].size()) - 1;
  Trajectory q(agents, horizon, 2);
  for (int a = 0; a < agents; ++a) {
    for (int t = 0; t <= horizon; ++t) {
      q.at(a, t)[0] = rows[a][t][0].get<double>();
      q.at(a, t)[1] = rows[a][t][1].get<double>();
    }
  }
  return q;
}

InformationOptions ToolboxOptions() {
  InformationOptions o;
  o.grid = MapGrid{Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10), 1.0};
  o.sigma = 1.0;
  o.gain = 1.0;
  o.process_noise = 0.01;
  o.softmin_temperature = 1.0;
  o.fusion = Fusion::kPerAgent;
  o.measure_start = o.measure_goal = false;
  return o;
}

TEST(InformationFixtures, ReproduceStoredMapsAndObjectives) {
  const auto files = FixtureFiles();
  if (files.empty()) GTEST_SKIP() << "no fixtures in " << VIGIL_FIXTURES_DIR;
  const InformationObjective objective(ToolboxOptions());
  ASSERT_EQ(objective.locations().size(), 121u);
  for (const fs::path& path : files) {
    SCOPED_TRACE(path.filename().string());
    std::ifstream in(path);
    const nlohmann::json fixture = nlohmann::json::parse(in);
    const Trajectory q = ReadTrajectory(fixture.at("final_trajectory"));
    const auto& stored = fixture.at("final_information_map_stored");

    const std::vector<double> map = objective.FinalInformation(q);
    const auto& values = stored.at("values");
    ASSERT_EQ(values.size(), 11u);
    for (int j = 0; j < 11; ++j) {
      for (int i = 0; i < 11; ++i) {
        // Grid order: x fastest, so location i + 11 j is (x = i, y = j).
        EXPECT_NEAR(map[i + 11 * j], values[j][i].get<double>(), 1e-9)
            << "x = " << i << ", y = " << j;
      }
    }
    const InformationStatistics s = objective.Statistics(q);
    EXPECT_NEAR(s.min, stored.at("min").get<double>(), 1e-9);
    EXPECT_NEAR(s.max, stored.at("max").get<double>(), 1e-9);
    EXPECT_NEAR(s.mean, stored.at("mean").get<double>(), 1e-9);
    // The toolbox minimised log sum exp(-Y_T) = -softmin (beta = 1), which
    // is our cost with weight 1.
    const double objective_stored =
        fixture.at("final_objective_stored").get<double>();
    EXPECT_NEAR(objective.Evaluate(q, nullptr), objective_stored, 1e-9);
    EXPECT_NEAR(-s.softmin, objective_stored, 1e-9);
  }
}

// The fixtures also hold an independent recomputation with one joint filter
// (all agents' measurements of a step added in the same update).
TEST(InformationFixtures, JointFilterMatchesIndependentRecomputation) {
  const auto files = FixtureFiles();
  if (files.empty()) GTEST_SKIP() << "no fixtures in " << VIGIL_FIXTURES_DIR;
  InformationOptions options = ToolboxOptions();
  options.fusion = Fusion::kJoint;
  const InformationObjective objective(options);
  for (const fs::path& path : files) {
    SCOPED_TRACE(path.filename().string());
    std::ifstream in(path);
    const nlohmann::json fixture = nlohmann::json::parse(in);
    const auto& joint =
        fixture.at("independent_recomputation_python").at("joint_filter");
    const Trajectory q = ReadTrajectory(fixture.at("final_trajectory"));
    const InformationStatistics s = objective.Statistics(q);
    EXPECT_NEAR(s.min, joint.at("min").get<double>(), 1e-9);
    EXPECT_NEAR(s.max, joint.at("max").get<double>(), 1e-9);
    EXPECT_NEAR(s.mean, joint.at("mean").get<double>(), 1e-9);
    EXPECT_NEAR(objective.Evaluate(q, nullptr),
                joint.at("objective").get<double>(), 1e-9);
  }
}

}  // namespace
}  // namespace vigil

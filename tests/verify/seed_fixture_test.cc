// The verifier against the violations that the fixtures' authors measured
// on the published final plan (shared/fixtures/README.md): waypoint
// penetrations and step lengths exactly, segment penetrations (their 101-
// point sampling) from below.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "vigil/geometry.h"
#include "vigil/problem.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

Eigen::VectorXd Point(const nlohmann::json& xy) {
  return Eigen::Vector2d(xy[0].get<double>(), xy[1].get<double>());
}

double RowViolation(const VerificationReport& report, const std::string& name) {
  for (const ConstraintViolation& row : report.constraints) {
    if (row.name == name) return row.violation;
  }
  ADD_FAILURE() << "no row " << name;
  return -1.0;
}

TEST(SeedFixtureTest, FinalResultViolations) {
  std::ifstream in(std::string(VIGIL_FIXTURES_DIR) + "/seed_final_result.json");
  if (!in) GTEST_SKIP() << "fixture not found";
  const nlohmann::json fixture = nlohmann::json::parse(in);
  const nlohmann::json& paths = fixture["final_trajectory"];
  const int n = fixture["agents"]["n_agent"].get<int>();
  const int horizon = static_cast<int>(paths[0].size()) - 1;
  Problem problem(2, horizon, fixture["v_max"]["value"].get<double>());
  for (int a = 0; a < n; ++a) {
    Agent agent;
    agent.name = "agent" + std::to_string(a + 1);
    agent.start = Point(fixture["agents"]["starts"][a]);
    agent.goal = Point(fixture["agents"]["goals"][a]);
    problem.AddAgent(agent);
  }
  const nlohmann::json& boxes = fixture["obstacles_boxes_xmin_xmax_ymin_ymax"];
  for (size_t k = 0; k < boxes.size(); ++k) {
    const nlohmann::json& b = boxes[k];
    const ConvexZone box = ConvexZone::Box(
        Eigen::Vector2d(b[0].get<double>(), b[2].get<double>()),
        Eigen::Vector2d(b[1].get<double>(), b[3].get<double>()));
    const std::string name = "box" + std::to_string(k);
    problem.AddZone(name + "_positions", box,
                    {.margin = 0.0, .segments = false});
    problem.AddZone(name + "_segments", box);
  }
  problem.AddBounds("map_edge", Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10));
  Trajectory q = problem.NewTrajectory();
  for (int a = 0; a < n; ++a) {
    for (int j = 0; j <= horizon; ++j) q.position(a, j) = Point(paths[a][j]);
  }
  const VerificationReport report = Verify(problem, q);
  const nlohmann::json& measured = fixture["measured_violations_final"];

  double travel = 0.0;
  for (int a = 0; a < n; ++a) {
    travel = std::max(
        travel, RowViolation(report, "travel/agent" + std::to_string(a + 1)));
    EXPECT_EQ(RowViolation(report, "start/agent" + std::to_string(a + 1)), 0.0);
    EXPECT_EQ(RowViolation(report, "goal/agent" + std::to_string(a + 1)), 0.0);
  }
  EXPECT_NEAR(travel, measured["velocity_excess"].get<double>(), 1e-12);
  EXPECT_NEAR(RowViolation(report, "map_edge"),
              measured["map_edge_excess"].get<double>(), 1e-12);
  for (size_t k = 0; k < boxes.size(); ++k) {
    const nlohmann::json& box = measured["obstacles"][k];
    const std::string name = "box" + std::to_string(k);
    EXPECT_NEAR(RowViolation(report, name + "_positions"),
                box["max_penetration_waypoints"].get<double>(), 1e-12);
    // Sampling 101 points of a step of at most ~0.5 m misses at most
    // 0.5 / 200 of the depth (the depth is 1-Lipschitz in arc length).
    const double sampled = box["max_penetration_segments"].get<double>();
    const double exact = RowViolation(report, name + "_segments");
    EXPECT_GE(exact, sampled - 1e-12) << name;
    EXPECT_LE(exact, sampled + 0.51 / 200.0) << name;
  }
}

}  // namespace
}  // namespace vigil

// The initial repair: straight lines through zones are rerouted round them.
// Every check reads the trajectory (segment tests, vigil::Verify), not the
// repair's own bookkeeping.
#include "solver/initial_repair.h"

#include <gtest/gtest.h>

#include "solver_test_problems.h"
#include "vigil/vigil.h"

namespace vigil::internal {
namespace {

// The deepest penetration of any of agent's segments into the zone, by
// dense sampling (independent of the repair's clipping).
double DeepestCrossing(const ConvexZone& zone, const Trajectory& q, int agent) {
  double deepest = -1e300;
  for (int j = 0; j < q.horizon(); ++j) {
    for (int k = 0; k <= 200; ++k) {
      const double s = k / 200.0;
      const Eigen::VectorXd p =
          (1 - s) * q.position(agent, j) + s * q.position(agent, j + 1);
      deepest = std::max(deepest, zone.Depth(p));
    }
  }
  return deepest;
}

// One agent from (0, 0) to (10, 0) in 20 steps of at most 0.8 m, a box
// centred on its straight line (the tunnel case).
Problem CrossingProblem(double box_half_height) {
  Problem problem(2, 20, 0.8);
  problem.AddAgent(testing::MakeAgent("a", {0, 0}, Eigen::Vector2d(10, 0)));
  problem.AddZone("box", ConvexZone::Box(Eigen::Vector2d(4, -box_half_height),
                                         Eigen::Vector2d(6, box_half_height)));
  return problem;
}

TEST(InitialRepair, RoutesAStraightLineRoundACentredBox) {
  Problem problem = CrossingProblem(1.0);
  Trajectory q = problem.StraightLine();
  const ConvexZone& zone =
      dynamic_cast<const ZoneConstraint&>(problem.constraint(1)).zone();
  ASSERT_GT(DeepestCrossing(zone, q, 0), 0.5);  // the guess tunnels
  EXPECT_EQ(RepairInitialGuess(problem, &q), 1);
  EXPECT_LE(DeepestCrossing(zone, q, 0), 0.0);
  // The fixed ends stay; the whole path keeps to one side of the box
  // (y >= 0 or y <= 0 throughout, not split).
  EXPECT_EQ(q.position(0, 0), Eigen::Vector2d(0, 0));
  EXPECT_EQ(q.position(0, 20), Eigen::Vector2d(10, 0));
  double lowest = 0.0, highest = 0.0;
  for (int j = 0; j <= 20; ++j) {
    lowest = std::min(lowest, q.position(0, j).y());
    highest = std::max(highest, q.position(0, j).y());
  }
  EXPECT_TRUE(lowest == 0.0 || highest == 0.0) << lowest << " " << highest;
  EXPECT_GT(std::max(-lowest, highest), 1.0);
  // The detour (10 + about 2 x (sqrt(1 + 4) - 2) m) fits in the travel
  // bound, so no step exceeds it (the verifier sees nothing violated).
  EXPECT_LE(Verify(problem, q).worst, 1e-9);
}

TEST(InitialRepair, KeepsADetourInsideTheKeepInBounds) {
  Problem problem = CrossingProblem(1.0);
  // Only the lower side is inside the bounds: the detour must take it.
  problem.AddBounds("map", Eigen::Vector2d(-1, -3), Eigen::Vector2d(11, 0.5));
  Trajectory q = problem.StraightLine();
  EXPECT_EQ(RepairInitialGuess(problem, &q), 1);
  for (int j = 0; j <= 20; ++j) EXPECT_LE(q.position(0, j).y(), 0.0);
  EXPECT_LE(Verify(problem, q).worst, 1e-9);
}

TEST(InitialRepair, LeavesAPathThatMissesTheZones) {
  Problem problem(2, 20, 0.8);
  problem.AddAgent(testing::MakeAgent("a", {0, 0}, Eigen::Vector2d(10, 0)));
  problem.AddAgent(testing::MakeAgent("b", {0, 3}, Eigen::Vector2d(10, 3)));
  problem.AddZone(
      "box", ConvexZone::Box(Eigen::Vector2d(4, -1), Eigen::Vector2d(6, 1)));
  Trajectory q = problem.StraightLine();
  const Trajectory before = q;
  // Agent a crosses (rerouted), agent b passes above (untouched).
  EXPECT_EQ(RepairInitialGuess(problem, &q), 1);
  for (int j = 0; j <= 20; ++j) {
    EXPECT_EQ(q.position(1, j), before.position(1, j));
  }
}

TEST(InitialRepair, LeavesARunWhoseFixedEndIsInsideTheZone) {
  Problem problem(2, 10, 1.0);
  problem.AddAgent(testing::MakeAgent("a", {5, 0}, Eigen::Vector2d(10, 0)));
  problem.AddZone(
      "box", ConvexZone::Box(Eigen::Vector2d(4, -1), Eigen::Vector2d(6, 1)));
  Trajectory q = problem.StraightLine();
  const Trajectory before = q;
  EXPECT_EQ(RepairInitialGuess(problem, &q), 0);
  EXPECT_EQ(q.data(), before.data());
}

TEST(InitialRepair, WidensARunTooShortForTheDetour) {
  // A thin wall crossed by two segments (one free position inside the
  // run): the run takes in neighbours until the detour fits the travel
  // bound (from q_2 to q_8: legs of 3.6, 0.3 and 3.6 m in 6 steps).
  Problem problem(2, 10, 2.0);
  problem.AddAgent(testing::MakeAgent("a", {0, 0}, Eigen::Vector2d(10, 0)));
  problem.AddZone("wall", ConvexZone::Box(Eigen::Vector2d(4.9, -2),
                                          Eigen::Vector2d(5.1, 2)));
  Trajectory q = problem.StraightLine();
  EXPECT_EQ(RepairInitialGuess(problem, &q), 1);
  const ConvexZone& zone =
      dynamic_cast<const ZoneConstraint&>(problem.constraint(1)).zone();
  EXPECT_LE(DeepestCrossing(zone, q, 0), 0.0);
  EXPECT_LE(Verify(problem, q).worst, 1e-9);
}

TEST(InitialRepair, LeavesThreeDimensionalProblems) {
  Problem problem(3, 10, 1.0);
  Agent agent;
  agent.name = "a";
  agent.start = Eigen::Vector3d(0, 0, 0);
  agent.goal = Eigen::VectorXd(Eigen::Vector3d(10, 0, 0));
  problem.AddAgent(agent);
  problem.AddZone("box", ConvexZone::Box(Eigen::Vector3d(4, -1, -1),
                                         Eigen::Vector3d(6, 1, 1)));
  Trajectory q = problem.StraightLine();
  const Trajectory before = q;
  EXPECT_EQ(RepairInitialGuess(problem, &q), 0);
  EXPECT_EQ(q.data(), before.data());
}

}  // namespace
// route_around_zones, the option's deprecated name, overrides it when set.
TEST(InitialRepair, TheDeprecatedNameOverridesWhenSet) {
  SolverOptions options;
  EXPECT_TRUE(InitialRepairOn(options));
  options.initial_repair = false;
  EXPECT_FALSE(InitialRepairOn(options));
  options.route_around_zones = true;
  EXPECT_TRUE(InitialRepairOn(options));
  options.initial_repair = true;
  options.route_around_zones = false;
  EXPECT_FALSE(InitialRepairOn(options));
}

}  // namespace vigil::internal

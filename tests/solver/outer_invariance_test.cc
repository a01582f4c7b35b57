// The safeguarded augmented Lagrangian does not depend on the problem's
// units: the same problem drawn in another length unit, or with its
// objective multiplied by a constant, converges to the correspondingly
// scaled solution.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "support/small_problems.h"
#include "vigil/vigil.h"

namespace vigil {
namespace {

using testing::MakeAgent;

// Three agents, a zone, a meeting and a waypoint on an information map,
// every length multiplied by `a`, the objective by `c`.
Problem Scene(double a, double c) {
  Problem problem(2, 24, 0.5 * a);
  problem.AddAgent(
      MakeAgent("r1", a * Eigen::Vector2d(0, 0), a * Eigen::Vector2d(6, 0)));
  problem.AddAgent(
      MakeAgent("r2", a * Eigen::Vector2d(0, 3), a * Eigen::Vector2d(6, 3)));
  problem.AddAgent(MakeAgent("r3", a * Eigen::Vector2d(3.3, -1),
                             a * Eigen::Vector2d(2.6, 5)));
  problem.AddBounds("map", a * Eigen::Vector2d(-1, -2),
                    a * Eigen::Vector2d(7, 6));
  problem.AddZone("box", ConvexZone::Box(a * Eigen::Vector2d(2, 1),
                                         a * Eigen::Vector2d(4, 2)));
  problem.AddMeeting("meet", 0, 1, StepWindow{10, 14}, 0.3 * a);
  problem.AddWaypoint("corner", a * Eigen::Vector2d(5, 5), 0.4 * a,
                      StepWindow{6, 18}, 2);
  InformationOptions info;
  info.grid =
      MapGrid{a * Eigen::Vector2d(0, -1), a * Eigen::Vector2d(6, 5), a * 1.0};
  info.sigma = a * 1.0;
  info.sensor_range = a * 3.0;
  info.weight = c;
  problem.AddObjectiveTerm(std::make_unique<InformationObjective>(info));
  return problem;
}

struct Result {
  SolverSummary summary;
  Trajectory q;
};

// The user's tolerances are lengths too: they are given in the same unit.
Result SolveScene(double a, double c) {
  Problem problem = Scene(a, c);
  SolverOptions options;
  options.method = SolverMethod::kAugmentedLagrangian;
  options.feasibility_tolerance *= a;
  options.polish_margin *= a;
  options.infeasibility_threshold *= a;
  Result result;
  result.q = problem.StraightLine();
  Solve(options, &problem, &result.q, &result.summary);
  return result;
}

// Largest |q_scaled / a - q| over all coordinates.
double LargestDifference(const Trajectory& scaled, double a,
                         const Trajectory& q) {
  double d = 0.0;
  for (size_t i = 0; i < q.data().size(); ++i) {
    d = std::max(d, std::abs(scaled.data()[i] / a - q.data()[i]));
  }
  return d;
}

TEST(OuterInvariance, ReferenceSceneConverges) {
  const Result base = SolveScene(1.0, 1.0);
  EXPECT_EQ(base.summary.status, SolverStatus::kConverged)
      << base.summary.message;
  EXPECT_LE(base.summary.worst_violation, 1e-6);
  EXPECT_LT(base.summary.final_objective, base.summary.initial_objective);
}

TEST(OuterInvariance, ObjectiveScaleDoesNotChangeTheSolution) {
  const Result base = SolveScene(1.0, 1.0);
  const Result scaled = SolveScene(1.0, 1024.0);
  ASSERT_EQ(scaled.summary.status, base.summary.status)
      << scaled.summary.message;
  EXPECT_EQ(scaled.summary.iterations, base.summary.iterations);
  EXPECT_LE(LargestDifference(scaled.q, 1.0, base.q), 1e-6);
  EXPECT_NEAR(scaled.summary.final_objective / 1024.0,
              base.summary.final_objective,
              1e-6 * std::abs(base.summary.final_objective));
}

TEST(OuterInvariance, LengthUnitDoesNotChangeTheSolution) {
  // Powers of two keep the scaled arithmetic exact.  The zone geometry's
  // tie tolerances (1e-9 (1 + |p|)) are not unit-free, so the two solves
  // agree to a small fraction of a step and their objectives to 1 %, not
  // to the last bit.
  const Result small = SolveScene(0.125, 1.0);
  const Result large = SolveScene(16.0, 1.0);
  ASSERT_EQ(small.summary.status, SolverStatus::kConverged)
      << small.summary.message;
  ASSERT_EQ(large.summary.status, SolverStatus::kConverged)
      << large.summary.message;
  const double step = 0.5 * 0.125;  // the small problem's travel bound
  EXPECT_LE(LargestDifference(large.q, 128.0, small.q), 0.1 * step);
  EXPECT_NEAR(large.summary.final_objective, small.summary.final_objective,
              1e-2 * std::abs(small.summary.final_objective));
}

}  // namespace
}  // namespace vigil

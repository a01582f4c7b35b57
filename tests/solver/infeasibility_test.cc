// Problems made infeasible on purpose must stop with kInfeasible and name
// the constraints at fault; feasible look-alikes must converge.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "solver_test_problems.h"

namespace vigil {
namespace {

using testing::AddPathEnergy;
using testing::MakeAgent;

bool Lists(const SolverSummary& summary, const std::string& name) {
  return std::find(summary.infeasible_constraints.begin(),
                   summary.infeasible_constraints.end(),
                   name) != summary.infeasible_constraints.end();
}

SolverSummary SolveFromStraightLine(Problem* problem, Trajectory* q) {
  SolverOptions options;
  options.max_iterations = 1000;
  if (std::getenv("VIGIL_SOLVER_LOG")) options.log = &std::cout;
  *q = problem->StraightLine();
  SolverSummary summary;
  Solve(options, problem, q, &summary);
  return summary;
}

// One agent that must visit (x, 0) by step 6, from (0, 0) with steps of 0.5.
Problem WaypointProblem(double x) {
  Problem problem(2, 10, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(1, 0)));
  problem.AddWaypoint("visit", Eigen::Vector2d(x, 0), 0.1, StepWindow{4, 6});
  AddPathEnergy(&problem);
  return problem;
}

TEST(Infeasibility, UnreachableWaypointIsReported) {
  Problem problem = WaypointProblem(4.5);  // needs 4.4 m in 6 steps of 0.5
  Trajectory q;
  const SolverSummary summary = SolveFromStraightLine(&problem, &q);
  ASSERT_EQ(summary.status, SolverStatus::kInfeasible) << summary.FullReport();
  EXPECT_TRUE(Lists(summary, "visit")) << summary.FullReport();
  EXPECT_GT(Verify(problem, q).worst, 0.1);
}

TEST(Infeasibility, ReachableWaypointConverges) {
  Problem problem = WaypointProblem(2.5);  // 2.4 m in 6 steps: feasible
  Trajectory q;
  const SolverSummary summary = SolveFromStraightLine(&problem, &q);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_LE(Verify(problem, q).worst, 1e-6);
}

// Two agents 10 m apart that must meet within steps [5, 8].
Problem MeetingProblem(double max_step) {
  Problem problem(2, 20, max_step);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(0, 1)));
  problem.AddAgent(MakeAgent("b", {10, 0}, Eigen::Vector2d(10, 1)));
  problem.AddMeeting("meet", 0, 1, StepWindow{5, 8}, 0.1);
  AddPathEnergy(&problem);
  return problem;
}

TEST(Infeasibility, MeetingTooFarForTheTimeIsReported) {
  Problem problem = MeetingProblem(0.3);  // closing speed 0.6 x 8 < 9.9
  Trajectory q;
  const SolverSummary summary = SolveFromStraightLine(&problem, &q);
  ASSERT_EQ(summary.status, SolverStatus::kInfeasible) << summary.FullReport();
  EXPECT_TRUE(Lists(summary, "meet")) << summary.FullReport();
}

TEST(Infeasibility, MeetingWithinReachConverges) {
  Problem problem = MeetingProblem(1.0);  // 5 m each in 8 steps of 1 m
  Trajectory q;
  const SolverSummary summary = SolveFromStraightLine(&problem, &q);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_LE(Verify(problem, q).worst, 1e-6);
}

TEST(Infeasibility, GoalOutOfReachOfTheTravelBoundIsReported) {
  Problem problem(2, 10, 0.5);  // 10 m in 10 steps of 0.5
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(10, 0)));
  AddPathEnergy(&problem);
  Trajectory q;
  const SolverSummary summary = SolveFromStraightLine(&problem, &q);
  ASSERT_EQ(summary.status, SolverStatus::kInfeasible) << summary.FullReport();
  EXPECT_TRUE(Lists(summary, "travel/a")) << summary.FullReport();
}

// A box above the straight path from (0, 0) to (6, 0) and a waypoint.
Problem WaypointAndZoneProblem(Eigen::Vector2d point) {
  Problem problem(2, 20, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(6, 0)));
  problem.AddZone(
      "box", ConvexZone::Box(Eigen::Vector2d(2, 0.5), Eigen::Vector2d(4, 2.5)));
  problem.AddWaypoint("visit", point, 0.1, StepWindow{0, 20});
  AddPathEnergy(&problem);
  return problem;
}

TEST(Infeasibility, WaypointInsideAZoneIsReported) {
  Problem problem = WaypointAndZoneProblem({3, 1.5});
  Trajectory q;
  const SolverSummary summary = SolveFromStraightLine(&problem, &q);
  ASSERT_EQ(summary.status, SolverStatus::kInfeasible) << summary.FullReport();
  EXPECT_TRUE(Lists(summary, "visit")) << summary.FullReport();
  EXPECT_TRUE(Lists(summary, "box")) << summary.FullReport();
}

TEST(Infeasibility, WaypointJustOutsideAZoneConverges) {
  Problem problem = WaypointAndZoneProblem({3, 0.3});
  Trajectory q;
  const SolverSummary summary = SolveFromStraightLine(&problem, &q);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_LE(Verify(problem, q).worst, 1e-6);
}

TEST(Infeasibility, DetectionCanBeSwitchedOff) {
  Problem problem(2, 10, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(10, 0)));
  AddPathEnergy(&problem);
  SolverOptions options;
  options.detect_infeasibility = false;
  options.max_iterations = 200;
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kMaxIterations);
  EXPECT_TRUE(summary.infeasible_constraints.empty());
}

}  // namespace
}  // namespace vigil

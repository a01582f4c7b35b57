// Problems made infeasible on purpose must stop with kInfeasible and name
// the constraints at fault; feasible look-alikes must converge.  Each case
// runs with both outer methods (the parameter).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <ostream>
#include <string>
#include <vector>

#include "solver_test_problems.h"
#include "support/solver_methods.h"
#include "vigil/memory_estimate.h"

namespace vigil {

// The method's name in test names and failure messages.
static void PrintTo(SolverMethod method, std::ostream* os) {
  *os << ToString(method);
}

namespace {

using testing::AddPathEnergy;
using testing::MakeAgent;

bool Lists(const SolverSummary& summary, const std::string& name) {
  return std::find(summary.infeasible_constraints.begin(),
                   summary.infeasible_constraints.end(),
                   name) != summary.infeasible_constraints.end();
}

// The outer method under test.
class Infeasibility : public ::testing::TestWithParam<SolverMethod> {
 protected:
  SolverOptions Options() const {
    SolverOptions options;
    options.method = GetParam();
    return options;
  }
  SolverSummary SolveFromStraightLine(Problem* problem, Trajectory* q,
                                      bool presolve = true) const;
};

SolverSummary Infeasibility::SolveFromStraightLine(Problem* problem,
                                                   Trajectory* q,
                                                   bool presolve) const {
  SolverOptions options = Options();
  options.max_iterations = 1000;
  options.presolve = presolve;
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

// The presolve sees it before iterating; without it, the detector.
TEST_P(Infeasibility, UnreachableWaypointIsReported) {
  for (const bool presolve : {true, false}) {
    Problem problem = WaypointProblem(4.5);  // needs 4.4 m in 6 steps of 0.5
    Trajectory q;
    const SolverSummary summary = SolveFromStraightLine(&problem, &q, presolve);
    ASSERT_EQ(summary.status, SolverStatus::kInfeasible)
        << summary.FullReport();
    EXPECT_TRUE(Lists(summary, "visit")) << summary.FullReport();
    EXPECT_EQ(summary.iterations == 0, presolve) << summary.FullReport();
    EXPECT_GT(Verify(problem, q).worst, 0.1);
  }
}

TEST_P(Infeasibility, ReachableWaypointConverges) {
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

TEST_P(Infeasibility, MeetingTooFarForTheTimeIsReported) {
  for (const bool presolve : {true, false}) {
    Problem problem = MeetingProblem(0.3);  // closing speed 0.6 x 8 < 9.9
    Trajectory q;
    const SolverSummary summary = SolveFromStraightLine(&problem, &q, presolve);
    ASSERT_EQ(summary.status, SolverStatus::kInfeasible)
        << summary.FullReport();
    EXPECT_TRUE(Lists(summary, "meet")) << summary.FullReport();
    EXPECT_EQ(summary.iterations == 0, presolve) << summary.FullReport();
  }
}

// Starts 10 m apart, 0.3 m/step each, goals at the starts, T = 20: meeting
// within 0.1 at step j needs 9.9 <= 0.6 j and 9.9 <= 0.6 (20 - j), i.e.
// 16.5 <= j <= 3.5.  The presolve stops before the first iteration.
TEST_P(Infeasibility, MeetingNoStepCanReachIsReportedAtOnce) {
  Problem problem(2, 20, 0.3);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(0, 0)));
  problem.AddAgent(MakeAgent("b", {10, 0}, Eigen::Vector2d(10, 0)));
  problem.AddMeeting("m13", 0, 1, StepWindow{3, 17}, 0.1);
  AddPathEnergy(&problem);
  Trajectory q;
  const SolverSummary summary = SolveFromStraightLine(&problem, &q);
  ASSERT_EQ(summary.status, SolverStatus::kInfeasible) << summary.FullReport();
  EXPECT_EQ(summary.iterations, 0);
  EXPECT_EQ(summary.infeasible_constraints, std::vector<std::string>{"m13"});
  const std::string why =
      "m13: no step of window 3..17 is reachable from the fixed starts/goals "
      "under the travel bounds";
  EXPECT_NE(summary.message.find(why), std::string::npos) << summary.message;
  const auto row =
      std::find_if(summary.constraints.begin(), summary.constraints.end(),
                   [](const ConstraintReport& c) { return c.name == "m13"; });
  ASSERT_NE(row, summary.constraints.end());
  EXPECT_EQ(row->presolve_note, why);
  EXPECT_GT(row->violation, 9.0);  // the straight lines stay 10 m apart
  EXPECT_NE(summary.FullReport().find(why), std::string::npos);
}

// The same agents with goals 1 m apart may meet at steps 17..18 only
// (1 <= 0.6 (20 - j) + 0.1 needs j <= 18).  The straight lines are closest
// at step 19, out of reach; the presolve excludes it and the solve
// converges.
TEST_P(Infeasibility, MeetingAtTheReachableStepsConverges) {
  Problem problem(2, 20, 0.3);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(4.5, 0)));
  problem.AddAgent(MakeAgent("b", {10, 0}, Eigen::Vector2d(5.5, 0)));
  problem.AddMeeting("m13", 0, 1, StepWindow{3, 19}, 0.1);
  AddPathEnergy(&problem);
  Trajectory q;
  const SolverSummary summary = SolveFromStraightLine(&problem, &q);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_EQ(summary.presolve_excluded_terms, 15);  // steps 3..16 and 19
  EXPECT_LE(Verify(problem, q).worst, 1e-6);
  // Without the presolve the distance row pulls toward step 19 and the
  // travel bounds fight it: the trap that the presolve removes.
  Trajectory trapped;
  const SolverSummary without =
      SolveFromStraightLine(&problem, &trapped, /*presolve=*/false);
  EXPECT_NE(without.status, SolverStatus::kConverged) << without.FullReport();
  EXPECT_GT(Verify(problem, trapped).worst, 1e-2);
}

TEST_P(Infeasibility, MeetingWithinReachConverges) {
  Problem problem = MeetingProblem(1.0);  // 5 m each in 8 steps of 1 m
  Trajectory q;
  const SolverSummary summary = SolveFromStraightLine(&problem, &q);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_LE(Verify(problem, q).worst, 1e-6);
}

TEST_P(Infeasibility, GoalOutOfReachOfTheTravelBoundIsReported) {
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

TEST_P(Infeasibility, WaypointInsideAZoneIsReported) {
  Problem problem = WaypointAndZoneProblem({3, 1.5});
  Trajectory q;
  const SolverSummary summary = SolveFromStraightLine(&problem, &q);
  ASSERT_EQ(summary.status, SolverStatus::kInfeasible) << summary.FullReport();
  EXPECT_TRUE(Lists(summary, "visit")) << summary.FullReport();
  EXPECT_TRUE(Lists(summary, "box")) << summary.FullReport();
}

TEST_P(Infeasibility, WaypointJustOutsideAZoneConverges) {
  Problem problem = WaypointAndZoneProblem({3, 0.3});
  Trajectory q;
  const SolverSummary summary = SolveFromStraightLine(&problem, &q);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_LE(Verify(problem, q).worst, 1e-6);
}

TEST_P(Infeasibility, DetectionCanBeSwitchedOff) {
  Problem problem(2, 10, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(10, 0)));
  AddPathEnergy(&problem);
  SolverOptions options = Options();
  options.detect_infeasibility = false;
  options.max_iterations = 200;
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kMaxIterations);
  EXPECT_TRUE(summary.infeasible_constraints.empty());
}

// Every position fixed (T = 1, start and goal given) and 2 m apart with a
// 1 m travel bound: nothing to optimise, but the culprit is still named.
TEST_P(Infeasibility, FixedTrajectoryNamesTheViolatedConstraint) {
  Problem problem(2, 1, 1.0);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(2, 0)));
  Trajectory q;
  const SolverSummary summary = SolveFromStraightLine(&problem, &q);
  EXPECT_EQ(summary.status, SolverStatus::kInfeasible);
  EXPECT_TRUE(Lists(summary, "travel/a")) << summary.FullReport();
}

// The memory limit refuses before iterating, naming the estimate; a limit
// above the estimate changes nothing.
TEST_P(Infeasibility, MemoryLimitRefusesAboveTheLimitAndSolvesBelowIt) {
  Problem problem = WaypointProblem(2.0);
  SolverOptions options = Options();
  options.max_memory_bytes = 1000;  // far below any working set
  Trajectory q = problem.StraightLine();
  const Trajectory start = q;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kMemoryLimit);
  EXPECT_FALSE(summary.IsSolutionUsable());
  EXPECT_EQ(summary.iterations, 0);
  EXPECT_NE(summary.message.find("max_memory_bytes = 1000"), std::string::npos)
      << summary.message;
  EXPECT_EQ(q.data(), start.data());

  options.max_memory_bytes = 1e9;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.message;

  options.max_memory_bytes = -1;
  EXPECT_NE(options.Validate().find("max_memory_bytes"), std::string::npos);
}

// 225 agents 0.6 m apart with a 0.5 m separation: the separation pairs are
// terms the constraint appends for the start, which the estimate must count
// (without them it is about 3x low).  A limit between the estimates before
// and after those terms must refuse.
Problem CrowdedProblem() {
  const int side = 15;
  Problem problem(2, 100, 0.1);
  for (int i = 0; i < side; ++i) {
    for (int k = 0; k < side; ++k) {
      problem.AddAgent(
          MakeAgent(std::string("a").append(std::to_string(i * side + k)),
                    {0.6 * i, 0.6 * k}, Eigen::Vector2d(0.6 * i + 5, 0.6 * k)));
    }
  }
  problem.AddSeparation("separation", 0.5);
  return problem;
}

TEST(MemoryLimit, CountsTheTermsAppendedForTheStart) {
  SolverOptions options;
  options.max_iterations = 1;
  Problem unrefreshed = CrowdedProblem();
  const MemoryEstimate before = EstimateMemory(unrefreshed, options);
  Problem problem = CrowdedProblem();
  Trajectory q = problem.StraightLine();
  for (int c = 0; c < problem.num_constraints(); ++c) {
    problem.mutable_constraint(c).UpdateTerms(q);
  }
  const MemoryEstimate after = EstimateMemory(problem, options);
  ASSERT_GT(after.total, 2 * before.total);

  Problem fresh = CrowdedProblem();
  options.max_memory_bytes =
      0.5 * static_cast<double>(before.total + after.total);
  SolverSummary summary;
  Solve(options, &fresh, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kMemoryLimit) << summary.message;
}

INSTANTIATE_TEST_SUITE_P(Methods, Infeasibility, testing::kEveryMethod,
                         testing::MethodName);

}  // namespace
}  // namespace vigil

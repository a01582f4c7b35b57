// The second start from the schedule before an INFEASIBLE verdict
// (lib/solver/schedule_restart.h): the guess it builds and when it
// overrules the verdict.
#include "solver/schedule_restart.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "solver/stop_condition.h"
#include "solver_test_problems.h"
#include "vigil/vigil.h"

namespace vigil::internal {
namespace {

using vigil::testing::MakeAgent;

// Agent a: (0,0) -> (10,0) in 20 steps of at most 1 m; agent b: (0,4) ->
// (10,4); no pins.
Problem TwoLanes() {
  Problem problem(2, 20, 1.0);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(10, 0)));
  problem.AddAgent(MakeAgent("b", {0, 4}, Eigen::Vector2d(10, 4)));
  return problem;
}

double Gap(const Trajectory& q, int a, int b, int step) {
  return (q.position(a, step) - q.position(b, step)).norm();
}

TEST(ScheduleStart, WithoutWaypointsOrMeetingsKeepsTheGuess) {
  Problem problem = TwoLanes();
  const Trajectory guess = problem.StraightLine();
  EXPECT_EQ(ScheduleStart(problem, guess).data(), guess.data());
}

// The waypoint (3, 3) lies 3√2 m from a's start and √58 m from its goal:
// the constant-speed step is round(20 · 4.243 / (4.243 + 7.616)) = 7.
TEST(ScheduleStart, PinsAWaypointAtTheConstantSpeedStep) {
  Problem problem = TwoLanes();
  problem.AddWaypoint("w", Eigen::Vector2d(3, 3), 0.0, StepWindow{2, 18}, 0);
  const Trajectory guess = problem.StraightLine();
  const Trajectory q = ScheduleStart(problem, guess);
  EXPECT_NEAR((q.position(0, 7) - Eigen::Vector2d(3, 3)).norm(), 0.0, 1e-12);
  // Linear between the pins, fixed ends kept, agent b untouched.
  const Eigen::Vector2d pin(3, 3), goal(10, 0);
  EXPECT_NEAR((q.position(0, 12) - (pin + 5.0 / 13.0 * (goal - pin))).norm(),
              0.0, 1e-12);
  EXPECT_NEAR((q.position(0, 3) - 3.0 / 7.0 * pin).norm(), 0.0, 1e-12);
  EXPECT_EQ(q.position(0, 0), guess.position(0, 0));
  EXPECT_EQ(q.position(0, 20), guess.position(0, 20));
  for (int j = 0; j <= 20; ++j)
    EXPECT_EQ(q.position(1, j), guess.position(1, j));
}

// A window that ends before the constant-speed step (7): the pin takes the
// window's last step.
TEST(ScheduleStart, PinsTheWaypointInsideItsWindow) {
  Problem problem = TwoLanes();
  problem.AddWaypoint("w", Eigen::Vector2d(3, 3), 0.0, StepWindow{2, 5}, 0);
  const Trajectory q = ScheduleStart(problem, problem.StraightLine());
  EXPECT_NEAR((q.position(0, 5) - Eigen::Vector2d(3, 3)).norm(), 0.0, 1e-12);
}

// A free end: the first step at which 1 m per step reaches 0.5 m from
// (6.5, 0) is 6; the agent then stays there (its guess, the start, is not a
// pin).
TEST(ScheduleStart, AFreeEndReachesTheWaypointAtTheFirstReachableStep) {
  Problem problem(2, 20, 1.0);
  problem.AddAgent(MakeAgent("a", {0, 0}, std::nullopt));
  problem.AddAgent(MakeAgent("b", {0, 4}, Eigen::Vector2d(10, 4)));
  problem.AddWaypoint("w", Eigen::Vector2d(6.5, 0), 0.5, StepWindow{1, 20}, 0);
  const Trajectory q = ScheduleStart(problem, problem.StraightLine());
  EXPECT_NEAR((q.position(0, 6) - Eigen::Vector2d(6.5, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((q.position(0, 5) - Eigen::Vector2d(6.5 * 5 / 6, 0)).norm(), 0.0,
              1e-12);
  EXPECT_NEAR((q.position(0, 20) - Eigen::Vector2d(6.5, 0)).norm(), 0.0, 1e-12);
}

// Among a waypoint's agents, the one whose guess passes nearest is pinned.
TEST(ScheduleStart, PinsTheWaypointToTheNearestOfItsAgents) {
  Problem problem = TwoLanes();
  problem.AddWaypoint("w", Eigen::Vector2d(5, 3), 0.0, StepWindow{2, 18});
  const Trajectory guess = problem.StraightLine();
  const Trajectory q = ScheduleStart(problem, guess);
  EXPECT_NEAR((q.position(1, 10) - Eigen::Vector2d(5, 3)).norm(), 0.0, 1e-12);
  for (int j = 0; j <= 20; ++j)
    EXPECT_EQ(q.position(0, j), guess.position(0, j));
}

// A meeting at distance 1 in steps 4..8 of two parallel lanes 4 m apart:
// the guesses are equally close at every step, the first (4) is taken, and
// both agents are pinned 1 m apart about the midpoint (2, 2), along the
// line between them.
TEST(ScheduleStart, PinsAMeetingAtTheClosestStepAboutTheMidpoint) {
  Problem problem = TwoLanes();
  problem.AddMeeting("m", 0, 1, StepWindow{4, 8}, 1.0);
  const Trajectory q = ScheduleStart(problem, problem.StraightLine());
  EXPECT_NEAR((q.position(0, 4) - Eigen::Vector2d(2, 1.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((q.position(1, 4) - Eigen::Vector2d(2, 2.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(Gap(q, 0, 1, 4), 1.0, 1e-12);
}

// Agent a is pinned at the waypoint (5, 1) at step 10; the meeting's
// closest step is then 10, and b joins a there, 0.5 m from it along b -> a.
TEST(ScheduleStart, TheMeetingPartnerJoinsAPinnedAgent) {
  Problem problem = TwoLanes();
  problem.AddWaypoint("w", Eigen::Vector2d(5, 1), 0.0, StepWindow{8, 12}, 0);
  problem.AddMeeting("m", 0, 1, StepWindow{4, 16}, 0.5);
  const Trajectory q = ScheduleStart(problem, problem.StraightLine());
  EXPECT_NEAR((q.position(0, 10) - Eigen::Vector2d(5, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((q.position(1, 10) - Eigen::Vector2d(5, 1.5)).norm(), 0.0, 1e-12);
}

TEST(ScheduleRestart, ChecksOnlyAnIteratedVerdictFromAColdStart) {
  SolverSummary summary;
  summary.status = SolverStatus::kInfeasible;
  summary.iterations = 40;
  EXPECT_TRUE(ChecksVerdictFromSchedule(summary, /*warm=*/false));
  EXPECT_FALSE(ChecksVerdictFromSchedule(summary, /*warm=*/true));
  summary.iterations = 0;  // the presolve's proof
  EXPECT_FALSE(ChecksVerdictFromSchedule(summary, false));
  summary.iterations = 40;
  for (SolverStatus other :
       {SolverStatus::kConverged, SolverStatus::kMaxIterations,
        SolverStatus::kDiverged, SolverStatus::kTimeLimit}) {
    summary.status = other;
    EXPECT_FALSE(ChecksVerdictFromSchedule(summary, false));
  }
}

TEST(ScheduleRestart, OnlyAVerifiedFeasiblePlanOverrulesTheVerdict) {
  SolverOptions options;
  options.feasibility_tolerance = 1e-6;
  SolverSummary second;
  second.status = SolverStatus::kMaxIterations;
  second.worst_violation = 1e-6;
  EXPECT_TRUE(OverrulesVerdict(second, options));
  second.worst_violation = 2e-6;
  EXPECT_FALSE(OverrulesVerdict(second, options));
  second.status = SolverStatus::kNumericalFailure;
  second.worst_violation = 0.0;
  EXPECT_FALSE(OverrulesVerdict(second, options));
  second.status = SolverStatus::kConverged;
  second.worst_violation = 0.0;
  EXPECT_TRUE(OverrulesVerdict(second, options));
}

// The second solve's time limit counts from the start of the whole solve,
// not from the first solve's own clock.  A poll hook sees whether the
// second solve ran: a solve checks its stop condition during its set-up.
class SecondSolveClock : public ::testing::Test {
 protected:
  void SetUp() override {
    StopCondition::SetPollHook([this](SolvePhase) {
      ++checks_;
      return false;
    });
  }
  void TearDown() override { StopCondition::SetPollHook({}); }

  // A verdict whose first solve took 10 ms of a 50 s limit that began
  // `ago` seconds before the check.
  void Check(double ago) {
    Problem problem = TwoLanes();
    problem.AddWaypoint("w", Eigen::Vector2d(3, 3), 0.0, StepWindow{2, 18}, 0);
    const Trajectory guess = problem.StraightLine();
    ASSERT_NE(ScheduleStart(problem, guess).data(), guess.data());
    SolverOptions options;
    options.time_limit_seconds = 50.0;
    options.max_iterations = 2;
    summary_.status = SolverStatus::kInfeasible;
    summary_.iterations = 40;
    summary_.total_seconds = 0.01;
    summary_.message = "verdict";
    trajectory_ = guess;
    SymbolicCache cache;
    SolverState state;
    const auto began = std::chrono::steady_clock::now() -
                       std::chrono::duration_cast<std::chrono::nanoseconds>(
                           std::chrono::duration<double>(ago));
    CheckVerdictFromSchedule(options, began, &problem, guess, {}, &cache,
                             &trajectory_, &summary_, &state);
  }

  int checks_ = 0;
  SolverSummary summary_;
  Trajectory trajectory_;
};

TEST_F(SecondSolveClock, NoSecondSolveOnceTheLimitIsSpent) {
  Check(/*ago=*/100.0);
  EXPECT_EQ(checks_, 0);
  EXPECT_EQ(summary_.status, SolverStatus::kInfeasible);
  EXPECT_EQ(summary_.message, "verdict");  // neither confirmed nor overruled
}

TEST_F(SecondSolveClock, ASecondSolveWithinTheLimit) {
  Check(/*ago=*/0.0);
  EXPECT_GT(checks_, 0);
  EXPECT_NE(summary_.message, "verdict");
}

}  // namespace
}  // namespace vigil::internal

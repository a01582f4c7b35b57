// The presolve's reachability rule on hand-computed windows, and the
// projection onto the admissible members of a union.
#include "solver/reachability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "vigil/vigil.h"

namespace vigil::internal {
namespace {

using Flags = std::vector<unsigned char>;
constexpr double kSlack = 1e-6;

Agent MakeAgent(const std::string& name, Eigen::Vector2d start,
                std::optional<Eigen::Vector2d> goal,
                std::optional<double> max_step = {}) {
  Agent agent{name, start, {}, max_step};
  if (goal) agent.goal = Eigen::VectorXd(*goal);
  return agent;
}

Flags Reachable(const Problem& problem, const std::string& name) {
  return ReachableTerms(problem, *problem.FindConstraint(name), kSlack);
}

// The paper's test 3 geometry: agents 1 and 3 end 5 m apart at 0.5 m/step,
// T = 40; meeting within 0.1 m needs 5 <= (40 - j) * 1 + 0.1, so j <= 35.
TEST(Reachability, PaperMeetingKeepsSteps33To35) {
  Problem problem(2, 40, 0.5);
  problem.AddAgent(MakeAgent("a1", {0, 0}, Eigen::Vector2d(10, 10)));
  problem.AddAgent(MakeAgent("a3", {5, 0}, Eigen::Vector2d(5, 10)));
  problem.AddMeeting("meet13", 0, 1, StepWindow{33, 37}, 0.1);
  EXPECT_EQ(Reachable(problem, "meet13"), (Flags{1, 1, 1, 0, 0}));
}

// Starts 10 m apart, 0.3 m/step each: 10 <= 0.6 j + 0.1 needs j >= 17.
// Free ends: no goal bound.
TEST(Reachability, MeetingOfFreeEndAgentsIsBoundedByTheStartsOnly) {
  Problem problem(2, 30, 0.3);
  problem.AddAgent(MakeAgent("a", {0, 0}, {}));
  problem.AddAgent(MakeAgent("b", {10, 0}, {}));
  problem.AddMeeting("meet", 0, 1, StepWindow{14, 20}, 0.1);
  EXPECT_EQ(Reachable(problem, "meet"), (Flags{0, 0, 0, 1, 1, 1, 1}));
}

// Same starts; goals back at the starts: 10 <= (30 - j) 0.6 + 0.1 needs
// j <= 13, so no step of 14..20 is reachable.  With one goal free, the
// goal bound does not apply.
TEST(Reachability, MeetingWithBothGoalsFixedIsBoundedByTheGoalsToo) {
  Problem fixed(2, 30, 0.3);
  fixed.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(0, 0)));
  fixed.AddAgent(MakeAgent("b", {10, 0}, Eigen::Vector2d(10, 0)));
  fixed.AddMeeting("meet", 0, 1, StepWindow{10, 20}, 0.1);
  EXPECT_EQ(Reachable(fixed, "meet"), Flags(11, 0));

  Problem one_free(2, 30, 0.3);
  one_free.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(0, 0)));
  one_free.AddAgent(MakeAgent("b", {10, 0}, {}));
  one_free.AddMeeting("meet", 0, 1, StepWindow{14, 20}, 0.1);
  EXPECT_EQ(Reachable(one_free, "meet"), (Flags{0, 0, 0, 1, 1, 1, 1}));
}

// Per-agent travel bounds add up: 0.2 + 0.8 = 1 m/step closing, starts
// 6.5 m apart, distance 0.5: j >= 6.  A bound met with equality counts.
TEST(Reachability, MeetingUsesEachAgentsOwnTravelBound) {
  Problem problem(2, 20, 0.5);
  problem.AddAgent(MakeAgent("slow", {0, 0}, {}, 0.2));
  problem.AddAgent(MakeAgent("fast", {6.5, 0}, {}, 0.8));
  problem.AddMeeting("meet", 0, 1, StepWindow{4, 8}, 0.5);
  EXPECT_EQ(Reachable(problem, "meet"), (Flags{0, 0, 1, 1, 1}));
}

// One agent (0, 0) -> (1, 0), T = 10, 0.5 m/step; point (2.5, 0), radius
// 0.1.  Segment j..j+1: 2.5 <= (j + 1) 0.5 + 0.1 needs j >= 4, and
// 1.5 <= (10 - j) 0.5 + 0.1 needs j <= 7.
TEST(Reachability, WaypointSegmentsBetweenStartAndGoalBounds) {
  Problem problem(2, 10, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(1, 0)));
  problem.AddWaypoint("visit", Eigen::Vector2d(2.5, 0), 0.1, StepWindow{0, 10});
  EXPECT_EQ(Reachable(problem, "visit"), (Flags{0, 0, 0, 0, 1, 1, 1, 1, 0, 0}));
}

// A single position j: 2.5 <= 0.5 j + 0.1 and 1.5 <= (10 - j) 0.5 + 0.1.
TEST(Reachability, WaypointAtASinglePosition) {
  Problem problem(2, 10, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(1, 0)));
  problem.AddWaypoint("at4", Eigen::Vector2d(2.5, 0), 0.1, StepWindow{4, 4});
  problem.AddWaypoint("at5", Eigen::Vector2d(2.5, 0), 0.1, StepWindow{5, 5});
  problem.AddWaypoint("at8", Eigen::Vector2d(2.5, 0), 0.1, StepWindow{8, 8});
  problem.AddWaypoint("at7", Eigen::Vector2d(2.5, 0), 0.1, StepWindow{7, 7});
  EXPECT_EQ(Reachable(problem, "at4"), Flags{0});
  EXPECT_EQ(Reachable(problem, "at5"), Flags{1});
  EXPECT_EQ(Reachable(problem, "at7"), Flags{1});
  EXPECT_EQ(Reachable(problem, "at8"), Flags{0});
}

// Any agent: terms agent-major.  The free-end agent "b" has no goal bound;
// "a" as above.  Window 3..9: segments 3..8.
TEST(Reachability, WaypointForAnyAgentWithAFreeEnd) {
  Problem problem(2, 10, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(1, 0)));
  problem.AddAgent(MakeAgent("b", {0, 0}, {}));
  problem.AddWaypoint("visit", Eigen::Vector2d(2.5, 0), 0.1, StepWindow{3, 9});
  EXPECT_EQ(Reachable(problem, "visit"),
            (Flags{0, 1, 1, 1, 1, 0, /* b: */ 0, 1, 1, 1, 1, 1}));
}

TEST(Reachability, OtherConstraintsAreNotJudged) {
  Problem problem(2, 10, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(1, 0)));
  problem.AddZone(
      "box", ConvexZone::Box(Eigen::Vector2d(8, 8), Eigen::Vector2d(9, 9)));
  EXPECT_TRUE(Reachable(problem, "travel/a").empty());
  EXPECT_TRUE(Reachable(problem, "box").empty());
}

TEST(Reachability, SummaryNamesRestrictedAndUnreachableConstraints) {
  Problem problem(2, 30, 0.3);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(0, 0)));
  problem.AddAgent(MakeAgent("b", {10, 0}, Eigen::Vector2d(10, 0)));
  problem.AddMeeting("never", 0, 1, StepWindow{14, 20}, 0.1);
  problem.AddWaypoint("visit", Eigen::Vector2d(1, 0), 0.1, StepWindow{0, 30},
                      0);
  const Reachability reachability(problem, kSlack);
  const int never = 2, visit = 3;  // after the two travel bounds
  ASSERT_EQ(reachability.unreachable().size(), 1u);
  EXPECT_EQ(reachability.unreachable()[0].constraint, never);
  EXPECT_EQ(reachability.unreachable()[0].message,
            "never: no step of window 14..20 is reachable from the fixed "
            "starts/goals under the travel bounds");
  EXPECT_FALSE(reachability.restricted(never));
  // 1 <= (j + 1) 0.3 + 0.1 needs j >= 2 and 1 <= (30 - j) 0.3 + 0.1 needs
  // j <= 27: segments 0, 1, 28 and 29 are excluded.
  EXPECT_TRUE(reachability.restricted(visit));
  EXPECT_EQ(reachability.num_excluded_terms(), 4);
  EXPECT_FALSE(reachability.admissible(visit, 1));
  EXPECT_TRUE(reachability.admissible(visit, 2));
  EXPECT_TRUE(reachability.admissible(visit, 27));
  EXPECT_FALSE(reachability.admissible(visit, 28));
  EXPECT_EQ(reachability.note(visit), "visit keeps 26 of 30 terms reachable");
  EXPECT_TRUE(reachability.note(0).empty());
}

// Nearest point of the union of the admissible balls {|d_t| <= distance}
// (excluded terms unchanged), by trying each member.
std::vector<double> BruteForceMeeting(const std::vector<double>& v,
                                      const Flags& admissible,
                                      double distance) {
  std::vector<double> best;
  double best_move = 0.0;
  for (size_t t = 0; t < admissible.size(); ++t) {
    if (!admissible[t]) continue;
    std::vector<double> z = v;
    const double norm = std::hypot(v[2 * t], v[2 * t + 1]);
    const double scale = norm > distance ? distance / norm : 1.0;
    z[2 * t] *= scale;
    z[2 * t + 1] *= scale;
    const double move = norm - norm * scale;
    if (best.empty() || move < best_move) best = z, best_move = move;
  }
  return best;
}

TEST(Reachability, MeetingProjectionChoosesAmongReachableStepsOnly) {
  Problem problem(2, 40, 0.5);
  problem.AddAgent(MakeAgent("a1", {0, 0}, Eigen::Vector2d(10, 10)));
  problem.AddAgent(MakeAgent("a3", {5, 0}, Eigen::Vector2d(5, 10)));
  problem.AddMeeting("meet13", 0, 1, StepWindow{33, 37}, 0.1);
  const int c = 2;
  const Reachability reachability(problem, kSlack);
  const Constraint& meeting = problem.constraint(c);
  const Flags admissible = Reachable(problem, "meet13");
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> v(10), z(10), again(10), scratch(10);
  for (int trial = 0; trial < 200; ++trial) {
    for (double& x : v) x = noise(rng);
    if (trial % 4 == 0) v[8] = v[9] = 0.0;  // excluded step 37 met exactly
    reachability.Project(meeting, c, v.data(), z.data(), scratch.data());
    // In the restricted set: some admissible step within the distance.
    bool inside = false;
    for (int t = 0; t < 3; ++t)
      inside |= std::hypot(z[2 * t], z[2 * t + 1]) <= 0.1 + 1e-12;
    EXPECT_TRUE(inside);
    const std::vector<double> expected = BruteForceMeeting(v, admissible, 0.1);
    for (int r = 0; r < 10; ++r) EXPECT_NEAR(z[r], expected[r], 1e-12);
    reachability.Project(meeting, c, z.data(), again.data(), scratch.data());
    for (int r = 0; r < 10; ++r) EXPECT_NEAR(again[r], z[r], 1e-12);
    // Aliased input and output give the same result.
    std::vector<double> alias = v;
    reachability.Project(meeting, c, alias.data(), alias.data(),
                         scratch.data());
    for (int r = 0; r < 10; ++r) EXPECT_EQ(alias[r], z[r]);
  }
}

TEST(Reachability, WaypointProjectionChoosesAmongReachableSegmentsOnly) {
  Problem problem(2, 10, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(1, 0)));
  problem.AddWaypoint("visit", Eigen::Vector2d(2.5, 0), 0.1, StepWindow{0, 10});
  const int c = 1;
  const Reachability reachability(problem, kSlack);
  const Constraint& waypoint = problem.constraint(c);
  const Flags admissible = Reachable(problem, "visit");  // segments 4..7
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> distance(0.0, 3.0);
  std::vector<double> v(10), z(10), again(10), scratch(10);
  for (int trial = 0; trial < 200; ++trial) {
    for (double& x : v) x = distance(rng);
    reachability.Project(waypoint, c, v.data(), z.data(), scratch.data());
    // Brute force: the admissible term nearest its set {d <= 0.1} moves.
    int best = -1;
    for (int t = 0; t < 10; ++t) {
      if (admissible[t] && (best < 0 || v[t] < v[best])) best = t;
    }
    for (int t = 0; t < 10; ++t) {
      const double expected = t == best ? std::min(v[t], 0.1) : v[t];
      EXPECT_EQ(z[t], expected) << "term " << t;
    }
    reachability.Project(waypoint, c, z.data(), again.data(), scratch.data());
    EXPECT_EQ(again, z);
  }
}

// The geometry above: the point of segment j at parameter s is within
// (j + s) 0.5 of the start and (10 - j - s) 0.5 of the goal, so it can be
// within 0.1 of (2.5, 0) only for 4.8 - j <= s <= 7.2 - j (the slack moves
// each bound by slack / 0.5).  Segment 4 keeps [0.8, 1], 7 keeps [0, 0.2];
// a free end leaves the upper bound at 1.
TEST(Reachability, WaypointSegmentsKeepTheirReachablePart) {
  Problem problem(2, 10, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(1, 0)));
  problem.AddAgent(MakeAgent("b", {0, 0}, {}));
  problem.AddWaypoint("visit", Eigen::Vector2d(2.5, 0), 0.1, StepWindow{0, 10},
                      0);
  problem.AddWaypoint("free", Eigen::Vector2d(2.5, 0), 0.1, StepWindow{0, 10},
                      1);
  const auto parts = [&](const std::string& name) {
    return ReachableSegmentParts(problem, *problem.FindConstraint(name),
                                 kSlack);
  };
  const std::vector<SegmentPart> visit = parts("visit");
  ASSERT_EQ(visit.size(), 10u);
  const double shift = kSlack / 0.5;
  EXPECT_FALSE(visit[3].reachable());
  EXPECT_NEAR(visit[4].lo, 0.8 - shift, 1e-12);
  EXPECT_EQ(visit[4].hi, 1.0);
  EXPECT_FALSE(visit[5].partial());
  EXPECT_FALSE(visit[6].partial());
  EXPECT_EQ(visit[7].lo, 0.0);
  EXPECT_NEAR(visit[7].hi, 0.2 + shift, 1e-12);
  EXPECT_FALSE(visit[8].reachable());
  const std::vector<SegmentPart> free_end = parts("free");
  ASSERT_EQ(free_end.size(), 10u);
  EXPECT_NEAR(free_end[4].lo, 0.8 - shift, 1e-12);
  EXPECT_EQ(free_end[9].hi, 1.0);
  EXPECT_FALSE(free_end[9].partial());
  // Positions, not segments, have no parts.
  problem.AddWaypoint("at5", Eigen::Vector2d(2.5, 0), 0.1, StepWindow{5, 5}, 0);
  EXPECT_TRUE(parts("at5").empty());
  EXPECT_TRUE(parts("travel/a").empty());
}

// A restricted term measures the distance to its part of the segment:
// segment (0, 0) -> (2, 0), point (0, 1): 1 to the whole segment, sqrt(2)
// to its part [0.5, 1] (nearest point (1, 0)); the Jacobian matches
// central differences.
TEST(Reachability, RestrictedSegmentTermMeasuresItsPart) {
  Problem problem(2, 10, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(1, 0)));
  WaypointConstraint& w = problem.AddWaypoint("visit", Eigen::Vector2d(0, 1),
                                              0.1, StepWindow{0, 10}, 0);
  const double x[4] = {0, 0, 2, 0};
  double d = 0.0, jacobian[4];
  w.EvaluateTerm(3, x, &d, jacobian);
  EXPECT_DOUBLE_EQ(d, 1.0);
  w.RestrictSegment(3, 0.5, 1.0);
  w.EvaluateTerm(3, x, &d, jacobian);
  EXPECT_DOUBLE_EQ(d, std::sqrt(2.0));
  const double y[4] = {0.3, -0.2, 1.7, 0.4};
  w.EvaluateTerm(3, y, &d, jacobian);
  for (int i = 0; i < 4; ++i) {
    double plus[4], minus[4], dp = 0.0, dm = 0.0;
    std::copy_n(y, 4, plus);
    std::copy_n(y, 4, minus);
    plus[i] += 1e-6;
    minus[i] -= 1e-6;
    w.EvaluateTerm(3, plus, &dp, nullptr);
    w.EvaluateTerm(3, minus, &dm, nullptr);
    EXPECT_NEAR(jacobian[i], (dp - dm) / 2e-6, 1e-7) << i;
  }
  w.EvaluateTerm(2, x, &d, nullptr);  // other terms stay whole
  EXPECT_DOUBLE_EQ(d, 1.0);
  w.RestrictSegment(3, 0.0, 1.0);
  w.EvaluateTerm(3, x, &d, nullptr);
  EXPECT_DOUBLE_EQ(d, 1.0);
  EXPECT_THROW(w.RestrictSegment(3, 0.6, 0.5), std::invalid_argument);
  EXPECT_THROW(w.RestrictSegment(10, 0.0, 1.0), std::invalid_argument);
}

// The augmented Lagrangian's solve measures restricted parts and leaves
// the problem's terms whole.
TEST(Reachability, SolveRestoresWholeSegments) {
  Problem problem(2, 10, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(1, 0)));
  WaypointConstraint& w = problem.AddWaypoint("visit", Eigen::Vector2d(2.5, 0),
                                              0.1, StepWindow{0, 10}, 0);
  ASSERT_TRUE(Reachability(problem, kSlack).restricted(1));
  Trajectory q = problem.StraightLine();
  SolverOptions options;
  options.method = SolverMethod::kAugmentedLagrangian;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.message;
  const double x[4] = {3.0, 0.0, 5.0, 0.0};  // segment 4's near end counts
  double d = 0.0;
  w.EvaluateTerm(4, x, &d, nullptr);
  EXPECT_DOUBLE_EQ(d, 0.5);
}

}  // namespace
}  // namespace vigil::internal

// Where SecureSolve places a meeting: candidate steps, the reachability
// test (against brute force) and the choice of observer and step.
#include "secure/meeting_choice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace vigil {
namespace {

using internal::CandidateSteps;
using internal::CanMeetAt;
using internal::ChooseMeeting;
using internal::Gap;

TEST(CandidateSteps, ClosedGapMiddleHalf) {
  const auto steps = CandidateSteps(Gap{0, 4, 12}, 20);
  EXPECT_EQ(steps.candidates, (StepWindow{6, 10}));
  EXPECT_EQ(steps.allowed, (StepWindow{5, 11}));
  // Length 2: only the middle step; length 1: nothing inside.
  EXPECT_EQ(CandidateSteps(Gap{0, 4, 6}, 20).candidates, (StepWindow{5, 5}));
  const auto none = CandidateSteps(Gap{0, 4, 5}, 20).candidates;
  EXPECT_GT(none.first, none.last);
}

TEST(CandidateSteps, OpenGapsNearTheirOpenEnd) {
  // Observed first at step 9: steps 0..4 of [0, 9).
  EXPECT_EQ(CandidateSteps(Gap{0, -1, 9}, 20).candidates, (StepWindow{0, 4}));
  EXPECT_EQ(CandidateSteps(Gap{0, -1, 9}, 20).allowed, (StepWindow{0, 8}));
  // Observed last at step 10 of 20: steps 16..20 (the second half).
  EXPECT_EQ(CandidateSteps(Gap{0, 10, -1}, 20).candidates,
            (StepWindow{16, 20}));
  EXPECT_EQ(CandidateSteps(Gap{0, 10, -1}, 20).allowed, (StepWindow{11, 20}));
  // Never observed: the middle half of the mission.
  EXPECT_EQ(CandidateSteps(Gap{0, -1, -1}, 20).candidates, (StepWindow{5, 15}));
}

// Two agents with goals; b possibly slower.
Problem Pair(const Eigen::Vector2d& sa, const Eigen::Vector2d& ga,
             const Eigen::Vector2d& sb, const Eigen::Vector2d& gb, int horizon,
             double vb) {
  Problem problem(2, horizon, 1.0);
  problem.AddAgent({"a", sa, ga, {}});
  problem.AddAgent({"b", sb, gb, vb});
  return problem;
}

// The distance between the reachable sets R_a(t) and R_b(t) (each the
// intersection of the ball around the start and the ball around the goal),
// from samples of their boundaries (arcs of the two circles, 0.13 m apart
// at most): 0 when a boundary sample of one lies in the other.
double BruteForceGap(const Problem& p, int t) {
  auto inside = [&](int agent, const Eigen::Vector2d& x) {
    const double v = p.max_step(agent);
    return (x - p.agent(agent).start).norm() <= v * t + 1e-9 &&
           (x - *p.agent(agent).goal).norm() <= v * (p.horizon() - t) + 1e-9;
  };
  auto boundary = [&](int agent) {
    std::vector<Eigen::Vector2d> points;
    const double v = p.max_step(agent);
    for (const auto& [centre, radius] :
         {std::pair{p.agent(agent).start, v * t},
          std::pair{*p.agent(agent).goal, v * (p.horizon() - t)}}) {
      for (int k = 0; k < 400; ++k) {
        const double angle = 2 * M_PI * k / 400;
        const Eigen::Vector2d x =
            centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        if (inside(agent, x)) points.push_back(x);
      }
    }
    return points;
  };
  const auto ba = boundary(0), bb = boundary(1);
  for (const auto& x : ba) {
    if (inside(1, x)) return 0.0;
  }
  for (const auto& y : bb) {
    if (inside(0, y)) return 0.0;
  }
  double best = 1e300;
  for (const auto& x : ba) {
    for (const auto& y : bb) best = std::min(best, (x - y).norm());
  }
  return best;
}

TEST(CanMeetAt, SoundAgainstBruteForceOnRandomPairs) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> c(-5, 5), speed(0.3, 1.0);
  int accepted = 0, rejected = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const int horizon = 8;
    Problem p = Pair({c(rng), c(rng)}, {c(rng), c(rng)}, {c(rng), c(rng)},
                     {c(rng), c(rng)}, horizon, speed(rng));
    // Only pairs whose goals can be reached at all.
    bool ok = true;
    for (int a = 0; a < 2; ++a) {
      ok &= (*p.agent(a).goal - p.agent(a).start).norm() <=
            p.max_step(a) * horizon;
    }
    if (!ok) continue;
    const Trajectory q = p.StraightLine();
    for (int t = 1; t < horizon; ++t) {
      const double d = 1.0;
      const bool can = CanMeetAt(p, q, 0, 1, t, d);
      const double gap = BruteForceGap(p, t);
      if (can) {
        ++accepted;
        // Sound: the sets do come within d (up to the grid).
        EXPECT_LE(gap, d + 0.15) << trial << " " << t;
      } else {
        ++rejected;
      }
    }
  }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(rejected, 0);
}

TEST(CanMeetAt, FixedEndsAndExactCases) {
  // Lanes 3 m apart, 1 m steps, 10 steps from x = 0 to x = 5.
  Problem p = Pair({0, 0}, {5, 0}, {0, 3}, {5, 3}, 10, 1.0);
  const Trajectory q = p.StraightLine();
  EXPECT_FALSE(CanMeetAt(p, q, 0, 1, 0, 1.0));   // starts are fixed
  EXPECT_FALSE(CanMeetAt(p, q, 0, 1, 10, 1.0));  // goals are fixed
  EXPECT_TRUE(CanMeetAt(p, q, 0, 1, 0, 3.0));    // already within 3 m
  EXPECT_TRUE(CanMeetAt(p, q, 0, 1, 5, 1.0));    // mid-mission: room to move
  // At step 1 each can move about 0.87 m sideways: 3 - 1.73 > 1.
  EXPECT_FALSE(CanMeetAt(p, q, 0, 1, 1, 1.0));
  EXPECT_TRUE(CanMeetAt(p, q, 0, 1, 1, 1.4));
}

TEST(ChooseMeeting, NearestObserverInTheMiddleOfTheGap) {
  Problem problem(2, 12, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 0), {}});
  problem.AddAgent({"far", Eigen::Vector2d(0, 5), Eigen::Vector2d(6, 5), {}});
  problem.AddAgent({"near", Eigen::Vector2d(0, 2), Eigen::Vector2d(6, 2), {}});
  const Trajectory q = problem.StraightLine();
  const auto choice = ChooseMeeting(problem, q, Gap{0, 0, 12}, 0.9, 1);
  ASSERT_TRUE(choice.has_value());
  EXPECT_EQ(choice->observer, 2);
  EXPECT_EQ(choice->step, 6);  // equal distances: the middle
  EXPECT_EQ(choice->window, (StepWindow{5, 7}));
  EXPECT_NEAR(choice->current_distance, 2.0, 1e-12);
}

// The split cost ranks before the distance: the observer drifts away, so
// the nearest step is the first candidate, but only step 7 leaves both
// pieces clear.
TEST(ChooseMeeting, SplitCostRanksBeforeTheDistance) {
  Problem problem(2, 12, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 0), {}});
  problem.AddAgent({"b", Eigen::Vector2d(0, 1), Eigen::Vector2d(6, 5), {}});
  const Trajectory q = problem.StraightLine();
  const internal::MeetingReach reach(problem);
  const auto nearest = ChooseMeeting(reach, problem, q, Gap{0, 0, 12}, 0.9, 0);
  ASSERT_TRUE(nearest.has_value());
  EXPECT_EQ(nearest->step, 3);  // candidates [3, 9]: the closest
  const auto uniform = ChooseMeeting(reach, problem, q, Gap{0, 0, 12}, 0.9, 0,
                                     [](int) { return 1; });
  ASSERT_TRUE(uniform.has_value());
  EXPECT_EQ(uniform->step, 3);
  EXPECT_EQ(uniform->split_cost, 1);
  const auto clear = ChooseMeeting(reach, problem, q, Gap{0, 0, 12}, 0.9, 0,
                                   [](int t) { return t == 7 ? 0 : 2; });
  ASSERT_TRUE(clear.has_value());
  EXPECT_EQ(clear->step, 7);
  EXPECT_EQ(clear->split_cost, 0);
  EXPECT_EQ(clear->window, (StepWindow{7, 7}));
}

TEST(ChooseMeeting, WindowStaysInsideTheGap) {
  Problem problem(2, 12, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 0), {}});
  problem.AddAgent({"b", Eigen::Vector2d(0, 1), Eigen::Vector2d(6, 1), {}});
  const Trajectory q = problem.StraightLine();
  const auto choice = ChooseMeeting(problem, q, Gap{0, 4, 6}, 0.9, 3);
  ASSERT_TRUE(choice.has_value());
  EXPECT_EQ(choice->window, (StepWindow{5, 5}));
}

TEST(ChooseMeeting, NoneForGapsWithoutInnerSteps) {
  Problem problem(2, 12, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 0), {}});
  problem.AddAgent({"b", Eigen::Vector2d(0, 1), Eigen::Vector2d(6, 1), {}});
  const Trajectory q = problem.StraightLine();
  EXPECT_FALSE(ChooseMeeting(problem, q, Gap{0, 4, 5}, 0.9, 1).has_value());
  EXPECT_FALSE(ChooseMeeting(problem, q, Gap{0, -1, 0}, 0.9, 1).has_value());
  EXPECT_FALSE(ChooseMeeting(problem, q, Gap{0, 12, -1}, 0.9, 1).has_value());
}

TEST(ChooseMeeting, NoneWhenNobodyCanGetClose) {
  Problem problem(2, 12, 0.5);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 0), {}});
  problem.AddAgent({"b", Eigen::Vector2d(0, 9), Eigen::Vector2d(6, 9), {}});
  const Trajectory q = problem.StraightLine();
  EXPECT_FALSE(ChooseMeeting(problem, q, Gap{0, 0, 12}, 0.9, 1).has_value());
}

// a and b walk lanes 4 m apart with a long wall between them; c walks
// 4.5 m on a's other side.  Travel bounds alone would let a and b meet in
// the middle (each can cover 2 m sideways), but around the wall's ends
// neither can get there and back in time: the straight-line test would
// choose b, the nearer agent, for an impossible meeting.
Problem WalledLanes() {
  Problem problem(2, 20, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0), {}});
  problem.AddAgent({"b", Eigen::Vector2d(0, 4), Eigen::Vector2d(10, 4), {}});
  problem.AddAgent(
      {"c", Eigen::Vector2d(0, -4.5), Eigen::Vector2d(10, -4.5), {}});
  problem.AddZone("wall", ConvexZone::Box(Eigen::Vector2d(-5, 1.5),
                                          Eigen::Vector2d(15, 2.5)));
  return problem;
}

TEST(CanMeetAt, ForbiddenZonesBlockTheWay) {
  const Problem walled = WalledLanes();
  const Trajectory q = walled.StraightLine();
  // The same lanes without the wall: the meeting is possible.
  Problem open(2, 20, 1.0);
  for (const Agent& agent : walled.agents()) open.AddAgent(agent);
  EXPECT_TRUE(CanMeetAt(open, q, 0, 1, 10, 0.9));
  // Through the wall it is not (the wall is 1 m thick: 0.9 m cannot reach
  // across it, and the way round is 10 m longer than a's budget allows).
  for (int t = 1; t < 20; ++t) {
    EXPECT_FALSE(CanMeetAt(walled, q, 0, 1, t, 0.9)) << t;
  }
  // c is on a's side: reachable.
  EXPECT_TRUE(CanMeetAt(walled, q, 0, 2, 10, 0.9));
  // A wall with open ends a and b can walk round: possible again.
  Problem short_wall(2, 20, 1.0);
  for (const Agent& agent : walled.agents()) short_wall.AddAgent(agent);
  short_wall.AddZone("wall", ConvexZone::Box(Eigen::Vector2d(4, 1.5),
                                             Eigen::Vector2d(6, 2.5)));
  EXPECT_TRUE(CanMeetAt(short_wall, q, 0, 1, 10, 0.9));
}

TEST(ChooseMeeting, DoesNotChooseAnObserverBehindAWall) {
  const Problem walled = WalledLanes();
  const Trajectory q = walled.StraightLine();
  const auto choice = ChooseMeeting(walled, q, Gap{0, 0, 20}, 0.9, 1);
  ASSERT_TRUE(choice.has_value());
  EXPECT_EQ(choice->observer, 2);  // c, not the nearer b behind the wall
}

}  // namespace
}  // namespace vigil

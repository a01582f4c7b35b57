// The meeting search allocates per agent, not per (candidate step,
// observer) pair: its inner loop works on stack vectors.
#include <gtest/gtest.h>

// GCC 12 reports a false -Wrestrict in an inlined std::string operator+
// of this test body at -O3 (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <chrono>
#include <cstdio>

#include "secure/meeting_choice.h"
#include "support/heap_counter.h"

namespace vigil {
namespace {

TEST(MeetingAllocation, ChooseMeetingAllocatesPerAgentNotPerPair) {
  // 60 agents on parallel lanes 1 m apart, 200 steps, a zone away from
  // them: 100 candidate steps x 59 observers.
  const int agents = 60, horizon = 200;
  Problem problem(2, horizon, 1.0);
  for (int a = 0; a < agents; ++a) {
    problem.AddAgent({"a" + std::to_string(a),
                      Eigen::Vector2d(0, a),
                      Eigen::Vector2d(100, a),
                      {}});
  }
  problem.AddZone("far", ConvexZone::Box(Eigen::Vector2d(40, -30),
                                         Eigen::Vector2d(60, -20)));
  const Trajectory q = problem.StraightLine();
  test_support::allocations = 0;
  test_support::counting = true;
  const auto choice = internal::ChooseMeeting(
      problem, q, internal::Gap{30, 0, horizon}, 0.9, 1);
  test_support::counting = false;
  ASSERT_TRUE(choice.has_value());
  EXPECT_TRUE(choice->observer == 29 || choice->observer == 31);
  // The old search allocated about 5 times per pair (29 500 here).
  std::printf("%ld allocations\n", test_support::allocations.load());
  EXPECT_LT(test_support::allocations.load(), 4 * agents)
      << test_support::allocations.load() << " allocations";
}

// SecureSolve tries the insecure gaps in turn until one can be split; the
// zones' visibility graph (O(V^3) to build) is shared by all of them
// instead of being rebuilt per gap.
TEST(MeetingAllocation, OneVisibilityGraphServesEveryGap) {
  // 30 agents on lanes 100 m apart (nobody can observe anybody), 100 box
  // zones between the lanes: 400 graph vertices.
  const int agents = 30, horizon = 40;
  Problem problem(2, horizon, 1.0);
  for (int a = 0; a < agents; ++a) {
    problem.AddAgent({"a" + std::to_string(a),
                      Eigen::Vector2d(0, 100.0 * a),
                      Eigen::Vector2d(30, 100.0 * a),
                      {}});
  }
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d corner(3.0 * (k % 10), 40.0 + 3.0 * (k / 10));
    problem.AddZone("z" + std::to_string(k),
                    ConvexZone::Box(corner, corner + Eigen::Vector2d(1, 1)));
  }
  const Trajectory q = problem.StraightLine();
  const auto start = std::chrono::steady_clock::now();
  const internal::MeetingReach reach(problem);
  const auto built = std::chrono::steady_clock::now();
  test_support::allocations = 0;
  test_support::counting = true;
  for (int a = 0; a < agents; ++a) {
    EXPECT_FALSE(internal::ChooseMeeting(reach, problem, q,
                                         internal::Gap{a, 0, horizon}, 0.9, 1)
                     .has_value());
  }
  test_support::counting = false;
  const auto searched = std::chrono::steady_clock::now();
  std::printf("graph %.3f s, %d searches %.3f s, %ld allocations\n",
              std::chrono::duration<double>(built - start).count(), agents,
              std::chrono::duration<double>(searched - built).count(),
              test_support::allocations.load());
  // Per gap: nothing (a graph rebuilt per gap allocates thousands).
  EXPECT_LT(test_support::allocations.load(), agents)
      << test_support::allocations.load() << " allocations";
}

}  // namespace
}  // namespace vigil

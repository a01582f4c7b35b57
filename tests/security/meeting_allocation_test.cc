// The meeting search allocates per agent, not per (candidate step,
// observer) pair (finding V10): its inner loop works on stack vectors.
#include <gtest/gtest.h>

// GCC 12 reports a false -Wrestrict in an inlined std::string operator+
// of this test body at -O3 (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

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

}  // namespace
}  // namespace vigil

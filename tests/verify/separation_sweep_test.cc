#include "verify/separation_sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "verify/segment_distance.h"

namespace vigil::internal {
namespace {

// Every pair, every segment: the reference for the broad phase.
PairApproach BruteForce(const Trajectory& q) {
  PairApproach best;
  for (int j = 0; j < q.horizon(); ++j) {
    for (int a = 0; a < q.num_agents(); ++a) {
      for (int b = a + 1; b < q.num_agents(); ++b) {
        const SegmentPoint p =
            ClosestApproach(q.at(a, j), q.at(a, j + 1), q.at(b, j),
                            q.at(b, j + 1), q.dimension());
        if (p.distance < best.distance) best = {p.distance, a, b, j, p.s};
      }
    }
  }
  return best;
}

// Random walks: n agents spread over a square of side `spread`, steps of
// about `step`, and every tenth agent taking huge strides.
Trajectory RandomWalks(int n, int horizon, int m, double spread, double step,
                       unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Trajectory q(n, horizon, m);
  for (int a = 0; a < n; ++a) {
    const double stride = a % 10 == 3 ? 40.0 * step : step;
    for (int i = 0; i < m; ++i) q.at(a, 0)[i] = 0.5 * spread * unit(rng);
    for (int j = 1; j <= horizon; ++j) {
      for (int i = 0; i < m; ++i) {
        q.at(a, j)[i] = q.at(a, j - 1)[i] + stride * unit(rng);
      }
    }
  }
  return q;
}

// Returns whether some pair comes within reach (so the case tests a find).
bool ExpectSameAsBruteForce(const Trajectory& q, double reach) {
  SeparationSweep sweep;
  const PairApproach fast = sweep.Closest(q, reach);
  const PairApproach slow = BruteForce(q);
  if (slow.distance < reach) {
    // Same narrow phase on the same pair: identical doubles.
    EXPECT_EQ(fast.distance, slow.distance);
  } else {
    EXPECT_GE(fast.distance, reach);
  }
  return slow.distance < reach;
}

TEST(SeparationSweepTest, TwoAgentsCrossingBetweenSteps) {
  Trajectory q(2, 1, 2);
  q.position(0, 0) << 0.0, 0.0;
  q.position(0, 1) << 2.0, 0.0;
  q.position(1, 0) << 1.3, -1.0;
  q.position(1, 1) << 1.3, 1.0;
  SeparationSweep sweep;
  const PairApproach closest = sweep.Closest(q, 0.5);
  EXPECT_NEAR(closest.distance, 0.15 * std::sqrt(2.0), 1e-14);
  EXPECT_EQ(closest.agent_a, 0);
  EXPECT_EQ(closest.agent_b, 1);
  EXPECT_EQ(closest.step, 0);
  EXPECT_NEAR(closest.s, 0.575, 1e-14);
}

TEST(SeparationSweepTest, FarPairsAreNotReported) {
  Trajectory q(2, 2, 3);
  for (int j = 0; j <= 2; ++j) {
    q.position(0, j) << j, 0.0, 0.0;
    q.position(1, j) << j, 5.0, 0.0;
  }
  SeparationSweep sweep;
  EXPECT_GE(sweep.Closest(q, 1.0).distance, 1.0);
  EXPECT_DOUBLE_EQ(sweep.Closest(q, 6.0).distance, 5.0);
}

TEST(SeparationSweepTest, PairExactlyAtReachAcrossACellBorder) {
  // Boxes grown by reach / 2 touch exactly; the pair must still be seen.
  Trajectory q(2, 1, 2);
  q.position(0, 0) << 0.0, 0.0;
  q.position(0, 1) << 0.0, 0.0;
  q.position(1, 0) << 1.0, 0.0;
  q.position(1, 1) << 1.0, 0.0;
  SeparationSweep sweep;
  EXPECT_DOUBLE_EQ(sweep.Closest(q, 1.0).distance, 1.0);
  EXPECT_DOUBLE_EQ(sweep.Closest(q, 1.0 + 1e-9).distance, 1.0);
}

TEST(SeparationSweepTest, SpreadAgentsMatchBruteForce2d) {
  int found = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Trajectory q = RandomWalks(300, 4, 2, 60.0, 0.8, seed);
    for (double reach : {0.05, 0.3, 1.0, 3.0}) {
      found += ExpectSameAsBruteForce(q, reach);
    }
  }
  EXPECT_GE(found, 12);
}

TEST(SeparationSweepTest, SpreadAgentsMatchBruteForce3d) {
  int found = 0;
  for (unsigned seed = 11; seed <= 14; ++seed) {
    const Trajectory q = RandomWalks(300, 4, 3, 20.0, 0.8, seed);
    for (double reach : {0.05, 0.3, 1.0, 3.0}) {
      found += ExpectSameAsBruteForce(q, reach);
    }
  }
  EXPECT_GE(found, 12);
}

TEST(SeparationSweepTest, ClusteredAndStationaryAgentsMatchBruteForce) {
  EXPECT_TRUE(ExpectSameAsBruteForce(RandomWalks(80, 3, 2, 0.5, 0.01, 7), 1.0));
  EXPECT_TRUE(ExpectSameAsBruteForce(RandomWalks(80, 3, 3, 4.0, 0.0, 8), 0.4));
}

TEST(SeparationSweepTest, HugeCoordinatesStillExact) {
  // Cell indices saturate far from the origin; pairs must not be lost.
  Trajectory q = RandomWalks(60, 3, 2, 10.0, 0.5, 9);
  for (int j = 0; j <= 3; ++j) {
    q.at(0, j)[0] = 1e15 + j;
    q.at(1, j)[0] = 1e15 + j + 0.25;
    q.at(0, j)[1] = q.at(1, j)[1] = 0.0;
  }
  EXPECT_TRUE(ExpectSameAsBruteForce(q, 1.0));
  SeparationSweep sweep;
  EXPECT_DOUBLE_EQ(sweep.Closest(q, 1.0).distance, BruteForce(q).distance);
}

TEST(SeparationSweepTest, OneAgentHasNoPairs) {
  Trajectory q(1, 3, 2);
  SeparationSweep sweep;
  EXPECT_TRUE(std::isinf(sweep.Closest(q, 1.0).distance));
}

}  // namespace
}  // namespace vigil::internal

#include "verify/segment_distance.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vigil::internal {
namespace {

TEST(SegmentDistanceTest, DistanceIsEuclidean) {
  const double a[3] = {1.0, 2.0, 3.0}, b[3] = {4.0, 6.0, 3.0};
  EXPECT_DOUBLE_EQ(Distance(a, b, 2), 5.0);
  EXPECT_DOUBLE_EQ(Distance(a, b, 3), 5.0);
}

TEST(SegmentDistanceTest, PointAboveTheMiddleOfASegment) {
  const double p[2] = {1.0, 0.1}, a[2] = {0.0, 0.0}, b[2] = {2.0, 0.0};
  const SegmentPoint closest = PointToSegment(p, a, b, 2);
  EXPECT_NEAR(closest.distance, 0.1, 1e-15);
  EXPECT_NEAR(closest.s, 0.5, 1e-15);
}

TEST(SegmentDistanceTest, PointBeyondAnEndIsMeasuredToThatEnd) {
  const double p[3] = {3.0, 1.0, 1.0}, a[3] = {0.0, 0.0, 0.0},
               b[3] = {2.0, 0.0, 0.0};
  const SegmentPoint closest = PointToSegment(p, a, b, 3);
  EXPECT_DOUBLE_EQ(closest.distance, std::sqrt(3.0));
  EXPECT_EQ(closest.s, 1.0);
  const double before[3] = {-1.0, 0.0, 2.0};
  EXPECT_DOUBLE_EQ(PointToSegment(before, a, b, 3).distance, std::sqrt(5.0));
  EXPECT_EQ(PointToSegment(before, a, b, 3).s, 0.0);
}

TEST(SegmentDistanceTest, DegenerateSegmentIsAPoint) {
  const double p[2] = {3.0, 4.0}, a[2] = {0.0, 0.0};
  EXPECT_DOUBLE_EQ(PointToSegment(p, a, a, 2).distance, 5.0);
}

TEST(SegmentDistanceTest, AgentsCrossingBetweenSteps) {
  // A moves (0,0) -> (2,0), B moves (1.3,-1) -> (1.3,1).  Relative position
  // (2s - 1.3, 1 - 2s): |.|^2 is least at 2s = 1.15, where it is 2 * 0.15^2.
  const double a0[2] = {0.0, 0.0}, a1[2] = {2.0, 0.0};
  const double b0[2] = {1.3, -1.0}, b1[2] = {1.3, 1.0};
  const SegmentPoint closest = ClosestApproach(a0, a1, b0, b1, 2);
  EXPECT_NEAR(closest.distance, 0.15 * std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(closest.s, 0.575, 1e-14);
  // Both positions are far apart: only the motion brings them close.
  EXPECT_GT(Distance(a0, b0, 2), 1.0);
  EXPECT_GT(Distance(a1, b1, 2), 1.0);
}

TEST(SegmentDistanceTest, AgentsThatMeetExactly3d) {
  const double a0[3] = {0.0, 0.0, 0.0}, a1[3] = {2.0, 2.0, 2.0};
  const double b0[3] = {2.0, 0.0, 2.0}, b1[3] = {0.0, 2.0, 0.0};
  const SegmentPoint closest = ClosestApproach(a0, a1, b0, b1, 3);
  EXPECT_NEAR(closest.distance, 0.0, 1e-15);
  EXPECT_NEAR(closest.s, 0.5, 1e-15);
}

TEST(SegmentDistanceTest, ParallelMotionKeepsTheDistance) {
  const double a0[2] = {0.0, 0.0}, a1[2] = {5.0, 1.0};
  const double b0[2] = {0.0, 2.0}, b1[2] = {5.0, 3.0};
  EXPECT_DOUBLE_EQ(ClosestApproach(a0, a1, b0, b1, 2).distance, 2.0);
}

TEST(SegmentDistanceTest, ClosestApproachMatchesDenseSampling) {
  // Deterministic pseudo-random cases; the sampled minimum may only exceed
  // the exact one by the sampling resolution.
  unsigned state = 12345;
  auto uniform = [&state]() {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / 16777216.0 * 4.0 - 2.0;
  };
  for (int trial = 0; trial < 200; ++trial) {
    double p[4][3];
    for (auto& point : p) {
      for (double& x : point) x = uniform();
    }
    const SegmentPoint exact = ClosestApproach(p[0], p[1], p[2], p[3], 3);
    double sampled = 1e300, speed = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double v = (p[1][i] - p[0][i]) - (p[3][i] - p[2][i]);
      speed += v * v;
    }
    const int n = 4000;
    for (int k = 0; k <= n; ++k) {
      const double s = static_cast<double>(k) / n;
      double sum = 0.0;
      for (int i = 0; i < 3; ++i) {
        const double x = (p[0][i] + s * (p[1][i] - p[0][i])) -
                         (p[2][i] + s * (p[3][i] - p[2][i]));
        sum += x * x;
      }
      sampled = std::min(sampled, std::sqrt(sum));
    }
    EXPECT_LE(exact.distance, sampled + 1e-12);
    EXPECT_GE(exact.distance, sampled - std::sqrt(speed) / (2.0 * n) - 1e-12);
  }
}

}  // namespace
}  // namespace vigil::internal

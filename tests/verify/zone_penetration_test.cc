#include "verify/zone_penetration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace vigil::internal {
namespace {

// The unit box [0,1]^m as half-spaces n . p < b.
ZonePenetration UnitBox(int m, double margin) {
  std::vector<Eigen::VectorXd> normals;
  std::vector<double> offsets;
  for (int i = 0; i < m; ++i) {
    Eigen::VectorXd n = Eigen::VectorXd::Zero(m);
    n[i] = 1.0;
    normals.push_back(n);
    offsets.push_back(1.0);
    normals.push_back(-n);
    offsets.push_back(0.0);
  }
  return ZonePenetration(normals, offsets, margin);
}

TEST(ZonePenetrationTest, PointDepthIsDistanceToTheNearestFace) {
  ZonePenetration box = UnitBox(2, 0.0);
  const double inside[2] = {0.5, 0.25}, outside[2] = {1.5, 0.5};
  EXPECT_DOUBLE_EQ(box.Point(inside), 0.25);
  EXPECT_EQ(box.Point(outside), 0.0);
  ZonePenetration grown = UnitBox(2, 0.75);
  EXPECT_DOUBLE_EQ(grown.Point(outside), 0.25);
}

TEST(ZonePenetrationTest, DiagonalThroughTheUnitSquare) {
  // (-0.5,-0.5) -> (1.5,1.5) passes the centre, 0.5 from every face.
  const double p0[2] = {-0.5, -0.5}, p1[2] = {1.5, 1.5};
  ZonePenetration box = UnitBox(2, 0.0);
  EXPECT_EQ(box.Point(p0), 0.0);
  EXPECT_EQ(box.Point(p1), 0.0);
  const SegmentPoint depth = box.Segment(p0, p1);
  EXPECT_NEAR(depth.distance, 0.5, 1e-15);
  EXPECT_NEAR(depth.s, 0.5, 1e-15);
  ZonePenetration grown = UnitBox(2, 0.1);
  EXPECT_NEAR(grown.Segment(p0, p1).distance, 0.6, 1e-15);
}

TEST(ZonePenetrationTest, CornerCut) {
  // (0.6,1.2) -> (1.2,0.6) cuts the corner (1,1); deepest at (0.9,0.9),
  // 0.1 from the faces x = 1 and y = 1.
  const double p0[2] = {0.6, 1.2}, p1[2] = {1.2, 0.6};
  ZonePenetration box = UnitBox(2, 0.0);
  EXPECT_NEAR(box.Segment(p0, p1).distance, 0.1, 1e-15);
  EXPECT_NEAR(box.Segment(p0, p1).s, 0.5, 1e-15);
  // With margin 0.25 the faces move to x = 1.25, y = 1.25: depth 0.35.
  EXPECT_NEAR(UnitBox(2, 0.25).Segment(p0, p1).distance, 0.35, 1e-15);
  // Reversing the segment changes nothing but s.
  EXPECT_NEAR(box.Segment(p1, p0).distance, 0.1, 1e-15);
}

TEST(ZonePenetrationTest, TouchingTheCornerIsNoPenetration) {
  const double p0[2] = {0.5, 1.5}, p1[2] = {1.5, 0.5};
  EXPECT_EQ(UnitBox(2, 0.0).Segment(p0, p1).distance, 0.0);
}

TEST(ZonePenetrationTest, SegmentPassingBesideTheZone) {
  const double p0[2] = {1.5, -1.0}, p1[2] = {1.5, 2.0};
  EXPECT_EQ(UnitBox(2, 0.0).Segment(p0, p1).distance, 0.0);
  // Grown by 0.6 the face x < 1.6 is 0.1 past the segment.
  EXPECT_NEAR(UnitBox(2, 0.6).Segment(p0, p1).distance, 0.1, 1e-15);
}

TEST(ZonePenetrationTest, SegmentEndingInsideIsDeepestAtItsEnd) {
  const double p0[2] = {-1.0, 0.5}, p1[2] = {0.3, 0.5};
  const SegmentPoint depth = UnitBox(2, 0.0).Segment(p0, p1);
  EXPECT_NEAR(depth.distance, 0.3, 1e-15);
  EXPECT_EQ(depth.s, 1.0);
}

TEST(ZonePenetrationTest, CubeDiagonalAndEdgeCut3d) {
  ZonePenetration cube = UnitBox(3, 0.0);
  const double p0[3] = {-1.0, -1.0, -1.0}, p1[3] = {2.0, 2.0, 2.0};
  EXPECT_NEAR(cube.Segment(p0, p1).distance, 0.5, 1e-15);
  // Across the edge x = y = 1 at z = 0.5: deepest at (0.9, 0.9, 0.5).
  const double q0[3] = {0.6, 1.2, 0.5}, q1[3] = {1.2, 0.6, 0.5};
  EXPECT_NEAR(cube.Segment(q0, q1).distance, 0.1, 1e-15);
  // The same cut near the face z = 0: limited by z = 0.05.
  const double r0[3] = {0.6, 1.2, 0.05}, r1[3] = {1.2, 0.6, 0.05};
  EXPECT_NEAR(cube.Segment(r0, r1).distance, 0.05, 1e-15);
}

TEST(ZonePenetrationTest, ScaledNormalsGiveTheSameDepth) {
  // Faces 2x < 2, -3x < 0, 0.5y < 0.5, -y < 0: the unit square again.
  std::vector<Eigen::VectorXd> normals = {
      Eigen::Vector2d(2.0, 0.0), Eigen::Vector2d(-3.0, 0.0),
      Eigen::Vector2d(0.0, 0.5), Eigen::Vector2d(0.0, -1.0)};
  ZonePenetration square(normals, {2.0, 0.0, 0.5, 0.0}, 0.1);
  const double p0[2] = {0.6, 1.2}, p1[2] = {1.2, 0.6};
  EXPECT_NEAR(square.Segment(p0, p1).distance, 0.2, 1e-15);
}

// Depth of x, straight from the definition.
double DirectDepth(const std::vector<Eigen::VectorXd>& normals,
                   const std::vector<double>& offsets, double margin,
                   const Eigen::VectorXd& x) {
  double depth = 1e300;
  for (size_t k = 0; k < normals.size(); ++k) {
    const double norm = normals[k].norm();
    depth =
        std::min(depth, offsets[k] / norm + margin - normals[k].dot(x) / norm);
  }
  return depth;
}

TEST(ZonePenetrationTest, RandomZonesMatchDenseSampling) {
  std::mt19937 rng(20261212);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int penetrating = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int m = 2 + trial % 2;
    const int faces = 3 + trial % 8;
    std::vector<Eigen::VectorXd> normals;
    std::vector<double> offsets;
    for (int k = 0; k < faces; ++k) {
      Eigen::VectorXd n(m);
      for (int i = 0; i < m; ++i) n[i] = unit(rng);
      // Unnormalised on purpose; the origin is inside (offsets > 0).
      normals.push_back(n * (1.5 + unit(rng)));
      offsets.push_back(normals.back().norm() * (1.0 + 0.5 * unit(rng)));
    }
    const double margin = 0.15 * (1.0 + unit(rng));
    Eigen::VectorXd p0(m), p1(m);
    for (int i = 0; i < m; ++i) {
      p0[i] = 2.0 * unit(rng);
      p1[i] = 2.0 * unit(rng);
    }
    ZonePenetration zone(normals, offsets, margin);
    const SegmentPoint exact = zone.Segment(p0.data(), p1.data());
    const int samples = 20000;
    double sampled = 0.0;
    for (int k = 0; k <= samples; ++k) {
      const double s = static_cast<double>(k) / samples;
      sampled = std::max(
          sampled, DirectDepth(normals, offsets, margin, p0 + s * (p1 - p0)));
    }
    // Depth is |p1 - p0|-Lipschitz in s (unit normals).
    const double resolution = (p1 - p0).norm() / (2.0 * samples);
    EXPECT_LE(sampled, exact.distance + 1e-12) << "trial " << trial;
    EXPECT_GE(sampled, exact.distance - resolution - 1e-12)
        << "trial " << trial;
    if (exact.distance > 0.0) {
      ++penetrating;
      EXPECT_NEAR(
          DirectDepth(normals, offsets, margin, p0 + exact.s * (p1 - p0)),
          exact.distance, 1e-12);
    }
    EXPECT_NEAR(zone.Point(p0.data()),
                std::max(0.0, DirectDepth(normals, offsets, margin, p0)),
                1e-14);
  }
  // The cases exercise both outcomes.
  EXPECT_GT(penetrating, 100);
  EXPECT_LT(penetrating, 390);
}

}  // namespace
}  // namespace vigil::internal

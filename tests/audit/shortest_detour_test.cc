// ShortestDetourThrough: hand-computed cases, degenerate ones, and random
// zones against brute-force sampling of their closures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>

#include "audit/random_zones.h"
#include "vigil/audit.h"

namespace vigil {
namespace {

using testing::RandomBoundedZone;
using testing::RandomPoint;
using testing::RandomUnboundedZone;
using testing::SampledDetour;

Eigen::VectorXd V(double x, double y) { return Eigen::Vector2d(x, y); }
Eigen::VectorXd V(double x, double y, double z) {
  return Eigen::Vector3d(x, y, z);
}
ConvexZone UnitSquare() { return ConvexZone::Box(V(0, 0), V(1, 1)); }
ConvexZone UnitCube() { return ConvexZone::Box(V(0, 0, 0), V(1, 1, 1)); }

double PathThrough(const Eigen::VectorXd& x, const Eigen::VectorXd& p1,
                   const Eigen::VectorXd& p2) {
  return (x - p1).norm() + (x - p2).norm();
}

// The minimiser lies in the closed zone and attains the length.
void ExpectConsistent(const ConvexZone& zone, const ZoneDetour& detour,
                      const Eigen::VectorXd& p1, const Eigen::VectorXd& p2) {
  ASSERT_TRUE(std::isfinite(detour.length));
  ASSERT_EQ(detour.point.size(), zone.dimension());
  EXPECT_GE(zone.Depth(detour.point), -1e-9);
  EXPECT_NEAR(PathThrough(detour.point, p1, p2), detour.length, 1e-9);
}

TEST(ShortestDetourTest, SquareHandComputed) {
  const ConvexZone square = UnitSquare();
  // One focus twice: twice the distance to the nearest point (1, 0.5).
  ZoneDetour d = ShortestDetourThrough(square, V(2, 0.5), V(2, 0.5));
  EXPECT_NEAR(d.length, 2.0, 1e-12);
  EXPECT_NEAR((d.point - V(1, 0.5)).norm(), 0.0, 1e-12);
  // Both foci 1 above the top edge: reflection gives the edge midpoint.
  d = ShortestDetourThrough(square, V(-1, 2), V(2, 2));
  EXPECT_NEAR(d.length, 2.0 * std::sqrt(1.5 * 1.5 + 1.0), 1e-12);
  EXPECT_NEAR((d.point - V(0.5, 1)).norm(), 0.0, 1e-12);
  // Reflection lands beyond the edge: the corner (1, 1) is the minimiser.
  d = ShortestDetourThrough(square, V(2, 3), V(4, 2));
  EXPECT_NEAR(d.length, std::sqrt(1.0 + 4.0) + std::sqrt(9.0 + 1.0), 1e-12);
  EXPECT_NEAR((d.point - V(1, 1)).norm(), 0.0, 1e-12);
  // The segment crosses the square: no detour.
  d = ShortestDetourThrough(square, V(-1, 0.5), V(2, 0.5));
  EXPECT_NEAR(d.length, 3.0, 1e-12);
  ExpectConsistent(square, d, V(-1, 0.5), V(2, 0.5));
  // A focus inside.
  d = ShortestDetourThrough(square, V(0.5, 0.5), V(3, 4));
  EXPECT_NEAR(d.length, (V(3, 4) - V(0.5, 0.5)).norm(), 1e-12);
  EXPECT_GE(square.Depth(d.point), -1e-12);
}

TEST(ShortestDetourTest, CubeHandComputed) {
  const ConvexZone cube = UnitCube();
  ZoneDetour d = ShortestDetourThrough(cube, V(2, 2, 2), V(2, 2, 2));
  EXPECT_NEAR(d.length, 2.0 * std::sqrt(3.0), 1e-12);  // corner
  EXPECT_NEAR((d.point - V(1, 1, 1)).norm(), 0.0, 1e-12);
  d = ShortestDetourThrough(cube, V(0.5, 0.5, 3), V(0.5, 0.5, 3));
  EXPECT_NEAR(d.length, 4.0, 1e-12);  // face
  EXPECT_NEAR((d.point - V(0.5, 0.5, 1)).norm(), 0.0, 1e-12);
  d = ShortestDetourThrough(cube, V(2, 2, 0.5), V(2, 2, 0.5));
  EXPECT_NEAR(d.length, 2.0 * std::sqrt(2.0), 1e-12);  // edge
  EXPECT_NEAR((d.point - V(1, 1, 0.5)).norm(), 0.0, 1e-12);
  // Foci above the top face on either side: reflection through z = 1.
  d = ShortestDetourThrough(cube, V(0.2, 0.5, 2), V(0.8, 0.5, 4));
  EXPECT_NEAR(d.length, (V(0.2, 0.5, 2) - V(0.8, 0.5, -2)).norm(), 1e-12);
  ExpectConsistent(cube, d, V(0.2, 0.5, 2), V(0.8, 0.5, 4));
  // Segment through the cube.
  d = ShortestDetourThrough(cube, V(-1, 0.5, 0.5), V(3, 0.5, 0.5));
  EXPECT_NEAR(d.length, 4.0, 1e-12);
}

TEST(ShortestDetourTest, UnboundedZones) {
  // Half-plane y < 0: reflection of p2 to (4, -1).
  const ConvexZone half = ConvexZone::Halfspaces({V(0, 1)}, {0.0});
  ZoneDetour d = ShortestDetourThrough(half, V(0, 1), V(4, 1));
  EXPECT_NEAR(d.length, 2.0 * std::sqrt(5.0), 1e-12);
  EXPECT_NEAR((d.point - V(2, 0)).norm(), 0.0, 1e-12);
  // Far away foci (beyond any fixed clipping box) are still exact.
  d = ShortestDetourThrough(half, V(0, 1e7), V(0, 1e7));
  EXPECT_NEAR(d.length, 2e7, 1e-6);
  // Half-space z < 0 in 3-D.
  const ConvexZone half3 = ConvexZone::Halfspaces({V(0, 0, 1)}, {0.0});
  d = ShortestDetourThrough(half3, V(0, 0, 1), V(2, 0, 3));
  EXPECT_NEAR(d.length, std::sqrt(20.0), 1e-12);
  // Dihedral wedge x < 0, y < 0 (an edge that is a whole line).
  const ConvexZone wedge =
      ConvexZone::Halfspaces({V(1, 0, 0), V(0, 1, 0)}, {0.0, 0.0});
  d = ShortestDetourThrough(wedge, V(1, 1, 5), V(1, 1, -5));
  EXPECT_NEAR(d.length, 2.0 * std::sqrt(2.0 + 25.0), 1e-12);
  EXPECT_NEAR((d.point - V(0, 0, 0)).norm(), 0.0, 1e-9);
  // Strip 0 < x < 1 in 2-D, foci on one side.
  const ConvexZone strip =
      ConvexZone::Halfspaces({V(1, 0), V(-1, 0)}, {1.0, 0.0});
  d = ShortestDetourThrough(strip, V(3, 0), V(3, 10));
  EXPECT_NEAR(d.length, 2.0 * std::sqrt(4.0 + 25.0), 1e-12);
}

TEST(ShortestDetourTest, EmptyZoneIsInfinitelyFar) {
  const ConvexZone empty =
      ConvexZone::Halfspaces({V(1, 0), V(-1, 0)}, {0.0, -1.0});  // x<0, x>1
  const ZoneDetour d = ShortestDetourThrough(empty, V(0, 0), V(1, 1));
  EXPECT_EQ(d.length, std::numeric_limits<double>::infinity());
  EXPECT_EQ(d.point.size(), 0);
  const ConvexZone empty3 = ConvexZone::Halfspaces(
      {V(1, 0, 0), V(-1, 0, 0), V(0, 1, 0)}, {0.0, -1.0, 5.0});
  EXPECT_EQ(ShortestDetourThrough(empty3, V(0, 0, 0), V(1, 1, 1)).length,
            std::numeric_limits<double>::infinity());
}

TEST(ShortestDetourTest, DegenerateInputs) {
  const ConvexZone square = UnitSquare();
  // Focus exactly on a vertex, on an edge, and both foci on an edge's line.
  EXPECT_NEAR(ShortestDetourThrough(square, V(1, 1), V(3, 1)).length, 2.0,
              1e-12);
  EXPECT_NEAR(ShortestDetourThrough(square, V(0.5, 0), V(0.5, -2)).length, 2.0,
              1e-12);
  EXPECT_NEAR(ShortestDetourThrough(square, V(2, 0), V(3, 0)).length, 1.0 + 2.0,
              1e-12);
  // Segment parallel to an edge, just outside.
  ZoneDetour d = ShortestDetourThrough(square, V(-1, 1.5), V(2, 1.5));
  EXPECT_NEAR(d.length, 2.0 * std::sqrt(1.5 * 1.5 + 0.25), 1e-12);
  // Duplicate and redundant faces change nothing.
  const ConvexZone padded = ConvexZone::Halfspaces(
      {V(-1, 0), V(1, 0), V(0, -1), V(0, 1), V(0, 1), V(1, 1)},
      {0.0, 1.0, 0.0, 1.0, 1.0, 5.0});
  for (const auto& [p1, p2] :
       {std::pair{V(2, 3), V(4, 2)}, std::pair{V(-1, 2), V(2, 2)}}) {
    EXPECT_NEAR(ShortestDetourThrough(padded, p1, p2).length,
                ShortestDetourThrough(square, p1, p2).length, 1e-12);
  }
  // A zone with an edge touching a sliver, and p1 == p2 inside.
  d = ShortestDetourThrough(square, V(0.3, 0.3), V(0.3, 0.3));
  EXPECT_EQ(d.length, 0.0);
  EXPECT_THROW(ShortestDetourThrough(square, V(0, 0, 0), V(0, 0, 0)),
               std::invalid_argument);
}

// Scaling and translating the whole picture scales the detour (relative
// accuracy holds from 1e-6 m to 1e6 m).
TEST(ShortestDetourTest, ScaleAndTranslationInvariant) {
  std::mt19937 rng(15);
  for (int dim : {2, 3}) {
    for (int c = 0; c < 50; ++c) {
      const Eigen::VectorXd centre = RandomPoint(rng, dim, -2.0, 2.0);
      const ConvexZone zone = RandomBoundedZone(rng, dim, centre);
      const Eigen::VectorXd p1 = RandomPoint(rng, dim, -6.0, 6.0);
      const Eigen::VectorXd p2 = RandomPoint(rng, dim, -6.0, 6.0);
      const double base = ShortestDetourThrough(zone, p1, p2).length;
      for (double scale : {1e-6, 1e6}) {
        const Eigen::VectorXd shift = RandomPoint(rng, dim, -3.0, 3.0) * scale;
        std::vector<double> offsets;
        for (int k = 0; k < zone.num_faces(); ++k) {
          offsets.push_back(scale * zone.offsets()[k] +
                            zone.normals()[k].dot(shift));
        }
        const ConvexZone moved =
            ConvexZone::Halfspaces(zone.normals(), offsets);
        const double length =
            ShortestDetourThrough(moved, scale * p1 + shift, scale * p2 + shift)
                .length;
        EXPECT_NEAR(length / scale, base, 1e-8 * (1.0 + base))
            << "dim " << dim << " case " << c << " scale " << scale;
      }
    }
  }
}

// Random zones and foci: the exact length is attained by a point of the
// closed zone (so it is >= the true minimum), no sample of the zone does
// better (so it is <= the true minimum up to rounding), and the samples come
// within `closeness` of it (the sampling is dense enough to catch a miss).
void CheckRandomCases(int dim, bool bounded, int cases, int rays,
                      double closeness, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> kind(0, 5);
  double worst_gap = 0.0;
  for (int c = 0; c < cases; ++c) {
    const Eigen::VectorXd centre = RandomPoint(rng, dim, -2.0, 2.0);
    const ConvexZone zone = bounded ? RandomBoundedZone(rng, dim, centre)
                                    : RandomUnboundedZone(rng, dim, centre);
    Eigen::VectorXd p1 = RandomPoint(rng, dim, -6.0, 6.0);
    Eigen::VectorXd p2 = RandomPoint(rng, dim, -6.0, 6.0);
    switch (kind(rng)) {
      case 0:
        p2 = p1;  // a ball
        break;
      case 1:
        p1 = centre + RandomPoint(rng, dim, -0.3, 0.3);  // focus inside
        break;
      case 2:
        p1 = centre + RandomPoint(rng, dim, -0.3, 0.3);  // both inside
        p2 = centre + RandomPoint(rng, dim, -0.3, 0.3);
        break;
      default:
        break;
    }
    const ZoneDetour detour = ShortestDetourThrough(zone, p1, p2);
    SCOPED_TRACE(::testing::Message() << "case " << c);
    ExpectConsistent(zone, detour, p1, p2);
    const double sampled =
        SampledDetour(zone, p1, p2, centre, 25.0, rays, 2000, rng);
    EXPECT_GE(sampled, detour.length - 1e-9);
    EXPECT_LE(sampled, detour.length + closeness);
    worst_gap = std::max(worst_gap, sampled - detour.length);
  }
  ::testing::Test::RecordProperty("worst_sampling_gap",
                                  std::to_string(worst_gap));
  std::printf("worst sampling gap %.3g\n", worst_gap);
}

TEST(ShortestDetourTest, RandomPolygonsMatchSampling) {
  CheckRandomCases(2, true, 300, 4000, 1e-3, 11);
}
TEST(ShortestDetourTest, RandomUnboundedPolygonsMatchSampling) {
  CheckRandomCases(2, false, 200, 4000, 1e-3, 12);
}
TEST(ShortestDetourTest, RandomPolytopesMatchSampling) {
  CheckRandomCases(3, true, 100, 20000, 1e-3, 13);
}
TEST(ShortestDetourTest, RandomUnboundedPolytopesMatchSampling) {
  CheckRandomCases(3, false, 100, 20000, 1e-3, 14);
}

}  // namespace
}  // namespace vigil

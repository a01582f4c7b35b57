// The zone constraint's segment depth: exact maximum (vs dense sampling of
// the segment) and the direction it pushes a segment that crosses a zone.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "constraint_test_util.h"
#include "vigil/constraints.h"

namespace vigil {
namespace {

// Every term from the constructor, so that term 0 is agent 0's first unit.
const ZoneOptions kAllTerms{0.0, true, ZoneOptions::kAllTerms};

double SegmentValue(const ZoneConstraint& c, const Eigen::VectorXd& a,
                    const Eigen::VectorXd& b, Eigen::VectorXd* gradient) {
  const int dim = c.dimension();
  std::vector<double> x(2 * dim), jacobian(2 * dim);
  Eigen::Map<Eigen::VectorXd>(x.data(), dim) = a;
  Eigen::Map<Eigen::VectorXd>(x.data() + dim, dim) = b;
  double d = 0.0;
  c.EvaluateTerm(0, x.data(), &d, jacobian.data());
  if (gradient)
    *gradient = Eigen::Map<Eigen::VectorXd>(jacobian.data(), 2 * dim);
  return d;
}

double SampledMaxDepth(const ConvexZone& zone, const Eigen::VectorXd& a,
                       const Eigen::VectorXd& b, int samples) {
  double best = -INFINITY;
  for (int i = 0; i <= samples; ++i) {
    const double s = static_cast<double>(i) / samples;
    best = std::max(best, zone.Depth((1.0 - s) * a + s * b));
  }
  return best;
}

// quantum > 0 rounds the endpoints to multiples of it, so that segments
// parallel to faces, plateaus and ties are common.
void ExpectDepthMatchesSampling(const ConvexZone& zone, double spread,
                                double quantum = 0.0) {
  const int dim = zone.dimension();
  ZoneConstraint c("zone", zone, 1, 1, kAllTerms);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-spread, spread);
  auto coordinate = [&] {
    const double x = u(rng);
    return quantum > 0.0 ? quantum * std::round(x / quantum) : x;
  };
  constexpr int kSamples = 20000;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::VectorXd a(dim), b(dim);
    for (int i = 0; i < dim; ++i) a[i] = coordinate(), b[i] = coordinate();
    Eigen::VectorXd gradient;
    const double value = SegmentValue(c, a, b, &gradient);
    EXPECT_TRUE(gradient.allFinite());
    const double sampled = SampledMaxDepth(zone, a, b, kSamples);
    // Depth is 1-Lipschitz in p, so the sampled maximum is within
    // |b - a| / (2 kSamples) of the true one, and never above it.
    EXPECT_GE(value, sampled - 1e-12) << "trial " << trial;
    EXPECT_LE(value, sampled + (b - a).norm() / (2.0 * kSamples) + 1e-12)
        << "trial " << trial;
  }
}

TEST(ZoneDepthTest, MatchesDenseSamplingForPolygon) {
  ExpectDepthMatchesSampling(
      ConvexZone::Polygon(
          {{1, 0}, {0.3, 1}, {-1, 0.6}, {-0.8, -0.7}, {0.5, -1}, {1.1, -0.4}}),
      2.0);
}

TEST(ZoneDepthTest, MatchesDenseSamplingForBox3d) {
  ExpectDepthMatchesSampling(ConvexZone::Box(Eigen::Vector3d(-1, -0.5, -0.3),
                                             Eigen::Vector3d(1, 0.5, 0.8)),
                             2.0);
}

TEST(ZoneDepthTest, MatchesDenseSamplingWithTiesAndPlateaus) {
  ExpectDepthMatchesSampling(
      ConvexZone::Box(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)), 2.0,
      0.5);
  ExpectDepthMatchesSampling(
      ConvexZone::Box(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1)),
      2.0, 0.5);
}

TEST(ZoneDepthTest, DegenerateSegmentIsPointDepth) {
  const ConvexZone zone = ConvexZone::Polygon({{1, 0}, {0, 1}, {-1, -1}});
  ZoneConstraint c("zone", zone, 1, 1, kAllTerms);
  const Eigen::Vector2d p(0.1, -0.2);
  Eigen::VectorXd g;
  EXPECT_NEAR(SegmentValue(c, p, p, &g), zone.Depth(p), 1e-15);
  EXPECT_TRUE(g.allFinite());
}

TEST(ZoneDepthTest, MatchesDenseSamplingForUnboundedHalfspaces) {
  ExpectDepthMatchesSampling(
      ConvexZone::Halfspaces({Eigen::Vector2d(1, 0.3), Eigen::Vector2d(-1, 2)},
                             {0.5, 1.0}),
      2.0);
}

TEST(ZoneDepthTest, PositionTermIsPointDepth) {
  const ConvexZone zone =
      ConvexZone::Box(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 2));
  ZoneConstraint c("zone", zone, 1, 2, {0.0, false, ZoneOptions::kAllTerms});
  ASSERT_EQ(c.num_terms(), 3);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const std::vector<double> x = testing::RandomVector(rng, 2, -3, 3);
    double d = 0.0;
    c.EvaluateTerm(trial % 3, x.data(), &d, nullptr);
    EXPECT_DOUBLE_EQ(d, zone.Depth(Eigen::Vector2d(x[0], x[1])));
  }
}

// A segment running through a long box, off-centre: the deepest points form
// a plateau along the nearer long face, and the push is sideways, out of
// that face, with no component along the segment.
TEST(ZoneDepthTest, CrossingSegmentIsPushedSideways) {
  const ConvexZone zone =
      ConvexZone::Box(Eigen::Vector2d(-2, -1), Eigen::Vector2d(2, 1));
  ZoneConstraint c("zone", zone, 1, 1, kAllTerms);
  Eigen::VectorXd g;
  const double d =
      SegmentValue(c, Eigen::Vector2d(-3, 0.1), Eigen::Vector2d(3, 0.1), &g);
  EXPECT_NEAR(d, 0.9, 1e-12);
  EXPECT_NEAR(g[0], 0.0, 1e-12);  // a's x
  EXPECT_NEAR(g[2], 0.0, 1e-12);  // b's x
  EXPECT_LT(g[1], 0.0);           // moving up reduces the depth
  EXPECT_LT(g[3], 0.0);
  EXPECT_NEAR(g[1] + g[3], -1.0, 1e-12);  // translation: unit rate
  // Central differences of a sideways translation agree.
  const double h = 1e-6;
  const Eigen::Vector2d up(0, h);
  const double fd = (SegmentValue(c, Eigen::Vector2d(-3, 0.1) + up,
                                  Eigen::Vector2d(3, 0.1) + up, nullptr) -
                     SegmentValue(c, Eigen::Vector2d(-3, 0.1) - up,
                                  Eigen::Vector2d(3, 0.1) - up, nullptr)) /
                    (2 * h);
  EXPECT_NEAR(fd, g[1] + g[3], 1e-8);
}

// A square centred on the segment: all four faces tie at the centre.  The
// push must still be sideways (not back along the path, which would split
// the path into halves pushed out of opposite faces).
TEST(ZoneDepthTest, CentredCrossingIsPushedSideways) {
  const ConvexZone zone =
      ConvexZone::Box(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  ZoneConstraint c("zone", zone, 1, 1, kAllTerms);
  Eigen::VectorXd g;
  const double d =
      SegmentValue(c, Eigen::Vector2d(-1.5, 0), Eigen::Vector2d(1.5, 0), &g);
  EXPECT_NEAR(d, 1.0, 1e-12);
  EXPECT_NEAR(g[0] + g[2], 0.0, 1e-12);
  EXPECT_NEAR(std::abs(g[1] + g[3]), 1.0, 1e-12);
}

// A segment cutting a corner: the maximum is where the entry and exit faces
// cross, and the exact gradient (dual weights) points out of the corner,
// perpendicular to the segment.
TEST(ZoneDepthTest, CornerCutUsesDualWeights) {
  const ConvexZone zone =
      ConvexZone::Box(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  ZoneConstraint c("zone", zone, 1, 1, kAllTerms);
  Eigen::VectorXd g;
  // From above the top face to the right of the right face, through (0.8, 0.8)
  const double d =
      SegmentValue(c, Eigen::Vector2d(0.4, 1.2), Eigen::Vector2d(1.2, 0.4), &g);
  EXPECT_NEAR(d, 0.2, 1e-12);
  const Eigen::Vector2d translation(g[0] + g[2], g[1] + g[3]);
  EXPECT_NEAR(translation.x(), -0.5, 1e-12);
  EXPECT_NEAR(translation.y(), -0.5, 1e-12);
}

TEST(ZoneDepthTest, SegmentOutsideIsNegative) {
  const ConvexZone zone =
      ConvexZone::Box(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  ZoneConstraint c("zone", zone, 1, 1, {0.2, true, ZoneOptions::kAllTerms});
  const double d = SegmentValue(c, Eigen::Vector2d(-3, 1.5),
                                Eigen::Vector2d(3, 1.5), nullptr);
  EXPECT_NEAR(d, -0.5, 1e-12);
  double z = 0.0;
  c.ProjectTerm(0, &d, &z);
  EXPECT_EQ(z, -0.5);
  const double inside = 0.3;
  c.ProjectTerm(0, &inside, &z);
  EXPECT_EQ(z, -0.2);
}

}  // namespace
}  // namespace vigil

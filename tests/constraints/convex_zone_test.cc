// ConvexZone: construction, validation messages, depth, inflation and the
// polygon outline.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "vigil/geometry.h"

namespace vigil {
namespace {

// Runs `make` and expects std::invalid_argument whose message has `text`.
template <class Make>
void ExpectInvalid(Make make, const std::string& text) {
  try {
    make();
    ADD_FAILURE() << "no exception; expected '" << text << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos)
        << "message: " << e.what();
  }
}

double Area(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % polygon.size()];
    twice += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * twice;  // positive for counter-clockwise
}

TEST(ConvexZoneTest, BoxDepthIsDistanceToNearestFace) {
  const ConvexZone box =
      ConvexZone::Box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 2, 1));
  EXPECT_EQ(box.dimension(), 3);
  EXPECT_EQ(box.num_faces(), 6);
  EXPECT_DOUBLE_EQ(box.Depth(Eigen::Vector3d(1, 1, 0.3)), 0.3);
  EXPECT_DOUBLE_EQ(box.Depth(Eigen::Vector3d(5, 1, 0.5)), -1.0);
  EXPECT_TRUE(box.Contains(Eigen::Vector3d(2, 1, 0.5)));
  EXPECT_FALSE(box.Contains(Eigen::Vector3d(2, 1, 1.0)));  // open set
}

TEST(ConvexZoneTest, BoxRejectsBadCorners) {
  ExpectInvalid(
      [] { ConvexZone::Box(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)); },
      "below max");
  ExpectInvalid(
      [] { ConvexZone::Box(Eigen::Vector2d(0, 0), Eigen::Vector3d(1, 1, 1)); },
      "differ in size");
  ExpectInvalid(
      [] {
        ConvexZone::Box(Eigen::VectorXd::Zero(4), Eigen::VectorXd::Ones(4));
      },
      "dimension 4");
}

TEST(ConvexZoneTest, PolygonAcceptsAnyVertexOrder) {
  const std::vector<Eigen::Vector2d> ccw = {{0, 0}, {2, 0}, {3, 1}, {1, 2}};
  std::vector<Eigen::Vector2d> shuffled = {ccw[2], ccw[0], ccw[3], ccw[1]};
  std::vector<Eigen::Vector2d> cw(ccw.rbegin(), ccw.rend());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 4);
  for (const auto& order : {ccw, shuffled, cw}) {
    const ConvexZone zone = ConvexZone::Polygon(order);
    EXPECT_EQ(zone.num_faces(), 4);
    const ConvexZone reference = ConvexZone::Polygon(ccw);
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector2d p(u(rng), u(rng));
      EXPECT_NEAR(zone.Depth(p), reference.Depth(p), 1e-12);
    }
    EXPECT_NEAR(Area(zone.PolygonVertices()), 3.5, 1e-9);  // shoelace
  }
}

TEST(ConvexZoneTest, PolygonDepthIsDistanceInside) {
  // Unit square given with a duplicate and a vertex in mid-edge.
  const ConvexZone zone =
      ConvexZone::Polygon({{0, 0}, {1, 0}, {1, 1}, {0.5, 1}, {0, 1}, {1, 0}});
  EXPECT_EQ(zone.num_faces(), 4);
  EXPECT_NEAR(zone.Depth(Eigen::Vector2d(0.2, 0.5)), 0.2, 1e-15);
  EXPECT_NEAR(zone.Depth(Eigen::Vector2d(0.5, 1.5)), -0.5, 1e-15);
}

TEST(ConvexZoneTest, PolygonValidation) {
  ExpectInvalid(
      [] {
        ConvexZone::Polygon({{0, 0}, {1, 1}, {0, 0}});
      },
      "at least 3 distinct vertices");
  ExpectInvalid(
      [] {
        ConvexZone::Polygon({{0, 0}, {1, 1}, {2, 2}, {3, 3}});
      },
      "collinear");
  ExpectInvalid(
      [] {
        ConvexZone::Polygon({{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}});
      },
      "not convex");
  ExpectInvalid(
      [] {
        ConvexZone::Polygon({{0, 0}, {1, 0}, {0, NAN}});
      },
      "non-finite");
}

TEST(ConvexZoneTest, HalfspacesAreNormalised) {
  const ConvexZone zone = ConvexZone::Halfspaces(
      {Eigen::Vector2d(3, 4), Eigen::Vector2d(0, -2)}, {10.0, 4.0});
  ASSERT_EQ(zone.num_faces(), 2);
  EXPECT_NEAR(zone.normals()[0].norm(), 1.0, 1e-15);
  EXPECT_NEAR(zone.offsets()[0], 2.0, 1e-15);
  EXPECT_NEAR(zone.offsets()[1], 2.0, 1e-15);
  // Same set: 3x + 4y < 10 and y > -2.
  EXPECT_NEAR(zone.Depth(Eigen::Vector2d(0, 0)), 2.0, 1e-15);
}

TEST(ConvexZoneTest, HalfspacesValidation) {
  ExpectInvalid([] { ConvexZone::Halfspaces({Eigen::Vector2d(0, 0)}, {1.0}); },
                "zero normal");
  ExpectInvalid(
      [] { ConvexZone::Halfspaces({Eigen::Vector2d(INFINITY, 0)}, {1.0}); },
      "non-finite");
  ExpectInvalid([] { ConvexZone::Halfspaces({Eigen::Vector2d(1, 0)}, {}); },
                "offsets");
  ExpectInvalid([] { ConvexZone::Halfspaces({}, {}); }, "no faces");
  ExpectInvalid(
      [] {
        ConvexZone::Halfspaces(
            {Eigen::Vector2d(1, 0), Eigen::Vector3d(1, 0, 0)}, {1.0, 1.0});
      },
      "wrong dimension");
}

TEST(ConvexZoneTest, InflatedGrowsEveryFace) {
  const ConvexZone zone = ConvexZone::Polygon({{0, 0}, {2, 0}, {1, 2}});
  const ConvexZone grown = zone.Inflated(0.3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 3);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2d p(u(rng), u(rng));
    EXPECT_NEAR(grown.Depth(p), zone.Depth(p) + 0.3, 1e-12);
  }
}

TEST(ConvexZoneTest, PolygonVerticesAreCounterClockwiseAndOnBoundary) {
  const ConvexZone zone = ConvexZone::Polygon(
      {{1, 0}, {0.3, 1}, {-1, 0.6}, {-0.8, -0.7}, {0.5, -1}});
  const std::vector<Eigen::Vector2d> vertices = zone.PolygonVertices();
  ASSERT_EQ(vertices.size(), 5u);
  EXPECT_GT(Area(vertices), 0.0);
  for (const auto& v : vertices) EXPECT_NEAR(zone.Depth(v), 0.0, 1e-9);
}

// A bounded zone reaching far beyond its face offsets is not clipped.
TEST(ConvexZoneTest, LongThinZoneKeepsItsVertices) {
  const ConvexZone zone = ConvexZone::Polygon({{0, -1}, {0, 1}, {2e4, 0}});
  const std::vector<Eigen::Vector2d> vertices = zone.PolygonVertices();
  ASSERT_EQ(vertices.size(), 3u);
  EXPECT_NEAR(Area(vertices), 2e4, 1e-6);
}

TEST(ConvexZoneTest, DepthRejectsWrongDimension) {
  const ConvexZone zone = ConvexZone::Polygon({{0, 0}, {1, 0}, {0, 1}});
  ExpectInvalid([&] { zone.Depth(Eigen::Vector3d(0, 0, 0)); }, "dimension 2");
}

TEST(ConvexZoneTest, UnboundedZoneIsClippedToALargeBox) {
  // Half-plane x < 1: an unbounded zone.
  const ConvexZone zone =
      ConvexZone::Halfspaces({Eigen::Vector2d(1, 0)}, {1.0});
  const std::vector<Eigen::Vector2d> vertices = zone.PolygonVertices();
  ASSERT_EQ(vertices.size(), 4u);
  EXPECT_GT(Area(vertices), 0.0);
  double max_x = -INFINITY, min_x = INFINITY;
  for (const auto& v : vertices) {
    max_x = std::max(max_x, v.x());
    min_x = std::min(min_x, v.x());
  }
  EXPECT_NEAR(max_x, 1.0, 1e-9);
  EXPECT_LE(min_x, -100.0);
}

TEST(ConvexZoneTest, EmptyZoneHasNoVertices) {
  const ConvexZone zone = ConvexZone::Halfspaces(
      {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0)}, {-1.0, -1.0});
  EXPECT_TRUE(zone.PolygonVertices().empty());
  EXPECT_THROW(
      ConvexZone::Box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1))
          .PolygonVertices(),
      std::invalid_argument);
}

}  // namespace
}  // namespace vigil

// Zone-avoiding path lengths (lib/secure/free_space.h): hand-computed
// detours, the conservative 3-D rule, symmetry, and random zones against a
// grid search.
#include "secure/free_space.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <vector>

namespace vigil {
namespace {

using internal::FreeSpace;

ConvexZone Box2(double x0, double y0, double x1, double y1) {
  return ConvexZone::Box(Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1));
}

double Distance(const FreeSpace& space, const Eigen::VectorXd& a,
                const Eigen::VectorXd& b) {
  return space.Distance(space.From(a), b);
}

TEST(FreeSpace, AroundABoxCorner) {
  const FreeSpace space({Box2(1, -1, 3, 1)}, 2);
  EXPECT_EQ(space.num_vertices(), 4);
  // (0, 0) -> (4, 0): over the corners (1, 1) and (3, 1): 2 + 2 sqrt(2).
  EXPECT_NEAR(Distance(space, Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 0)),
              2.0 + 2.0 * std::sqrt(2.0), 1e-5);
  // A free segment is its own length; touching the boundary is free.
  EXPECT_DOUBLE_EQ(
      Distance(space, Eigen::Vector2d(0, 2), Eigen::Vector2d(4, 3)),
      std::hypot(4.0, 1.0));
  EXPECT_DOUBLE_EQ(
      Distance(space, Eigen::Vector2d(0, 1), Eigen::Vector2d(4, 1)), 4.0);
  // Inside the zone: no path.
  EXPECT_EQ(Distance(space, Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0)),
            std::numeric_limits<double>::infinity());
}

TEST(FreeSpace, MarginsOfTheProblemsZones) {
  Problem problem(2, 10, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 0), {}});
  ZoneOptions options;
  options.margin = 0.5;
  problem.AddZone("box", Box2(1.5, -0.5, 2.5, 0.5), options);
  const FreeSpace space(problem);  // the box grown to [1, 3] x [-1, 1]
  EXPECT_NEAR(Distance(space, Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 0)),
              2.0 + 2.0 * std::sqrt(2.0), 1e-5);
  EXPECT_FALSE(space.Free(Eigen::Vector2d(1.2, 0.9)));
}

TEST(FreeSpace, ThreeDimensionsTrustOnlyStraightPaths) {
  const FreeSpace space(
      {ConvexZone::Box(Eigen::Vector3d(1, -1, -1), Eigen::Vector3d(3, 1, 1))},
      3);
  EXPECT_EQ(space.num_vertices(), 0);
  EXPECT_EQ(Distance(space, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 0, 0)),
            std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(
      Distance(space, Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(4, 0, 2)), 4.0);
}

// Overlapping and touching zones, and zones that run to infinity (whose
// polygon vertices are clipped to a far box): hand-computed lengths.
TEST(FreeSpace, OverlappingTouchingAndUnboundedZones) {
  const Eigen::Vector2d origin(0, 0);
  // An L of two overlapping boxes: under it, (1, -1), (3, -1), then
  // straight on (the boundaries' crossing is no vertex of a shortest path).
  const FreeSpace ell({Box2(1, -1, 3, 1), Box2(2, 0, 4, 3)}, 2);
  EXPECT_NEAR(Distance(ell, origin, Eigen::Vector2d(5, 0)),
              std::sqrt(2.0) + 2.0 + std::sqrt(5.0), 1e-5);
  // Boxes sharing the edge x = 2: the open zones leave the seam free, as
  // the solver's zone constraint does.
  const FreeSpace seam({Box2(1, -1, 2, 1), Box2(2, -1, 3, 1)}, 2);
  EXPECT_DOUBLE_EQ(
      Distance(seam, Eigen::Vector2d(2, -2), Eigen::Vector2d(2, 2)), 4.0);
  EXPECT_NEAR(Distance(seam, origin, Eigen::Vector2d(4, 0)),
              2.0 + 2.0 * std::sqrt(2.0), 1e-5);
  // The wedge y > |x|: round its apex.
  const FreeSpace wedge(
      {ConvexZone::Halfspaces({Eigen::Vector2d(1, -1), Eigen::Vector2d(-1, -1)},
                              {0.0, 0.0})},
      2);
  EXPECT_NEAR(Distance(wedge, Eigen::Vector2d(-2, 1), Eigen::Vector2d(2, 1)),
              2.0 * std::sqrt(5.0), 1e-5);
  // The strip -1 < y < 1 cuts the plane in two: its clipped vertices, far
  // out, give no way round.
  const FreeSpace strip(
      {ConvexZone::Halfspaces({Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)},
                              {1.0, 1.0})},
      2);
  EXPECT_GT(strip.num_vertices(), 0);
  EXPECT_EQ(Distance(strip, Eigen::Vector2d(0, 2), Eigen::Vector2d(0, -2)),
            std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(
      Distance(strip, Eigen::Vector2d(0, 2), Eigen::Vector2d(5, 1)),
      std::hypot(5.0, 1.0));
}

struct Box {
  double x0, y0, x1, y1;
  bool Contains(const Eigen::Vector2d& p) const {
    return p.x() > x0 && p.x() < x1 && p.y() > y0 && p.y() < y1;
  }
};

// Shortest 16-connected grid path (spacing h, from (-4, -4), cells x cells)
// among open boxes, each edge checked at 5 points: at most 1.03 times the
// true length (+ a cell) for 16 directions, and at least it up to the
// corners an edge can clip between its check points.
double GridDistance(const std::vector<Box>& boxes, const Eigen::Vector2d& a,
                    const Eigen::Vector2d& b, double h, int cells) {
  auto blocked = [&](const Eigen::Vector2d& p) {
    for (const Box& box : boxes) {
      if (box.Contains(p)) return true;
    }
    return false;
  };
  const Eigen::Vector2d origin(-4, -4);
  auto node = [&](int i, int j) {
    return Eigen::Vector2d(origin.x() + i * h, origin.y() + j * h);
  };
  // a and b lie on grid nodes.
  auto index = [&](const Eigen::Vector2d& p, int axis) {
    return static_cast<int>(std::lround((p[axis] - origin[axis]) / h));
  };
  const int si = index(a, 0), sj = index(a, 1);
  const int ti = index(b, 0), tj = index(b, 1);
  std::vector<double> dist(cells * cells, INFINITY);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[si * cells + sj] = 0.0;
  queue.push({0.0, si * cells + sj});
  const int moves[16][2] = {
      {1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 1},   {1, -1},  {-1, 1}, {-1, -1},
      {2, 1}, {1, 2}, {-1, 2}, {-2, 1}, {-2, -1}, {-1, -2}, {1, -2}, {2, -1}};
  while (!queue.empty()) {
    const auto [d, k] = queue.top();
    queue.pop();
    if (d > dist[k]) continue;
    const int i = k / cells, j = k % cells;
    if (i == ti && j == tj) return d;
    for (const auto& m : moves) {
      const int ni = i + m[0], nj = j + m[1];
      if (ni < 0 || nj < 0 || ni >= cells || nj >= cells) continue;
      const Eigen::Vector2d p = node(i, j), q = node(ni, nj);
      bool free = true;
      for (int s = 0; s <= 4 && free; ++s) {
        free = !blocked(p + (q - p) * (s / 4.0));
      }
      if (!free) continue;
      const double nd = d + (q - p).norm();
      if (nd < dist[ni * cells + nj]) {
        dist[ni * cells + nj] = nd;
        queue.push({nd, ni * cells + nj});
      }
    }
  }
  return INFINITY;
}

TEST(FreeSpace, RandomBoxesAgainstAGridSearch) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> corner(1.0, 7.0), size(0.5, 2.5);
  const double h = 0.1;
  int detours = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<Box> boxes;
    std::vector<ConvexZone> zones;
    for (int k = 0; k < 3; ++k) {
      const double x = corner(rng), y = corner(rng);
      boxes.push_back({x, y, x + size(rng), y + size(rng)});
      zones.push_back(Box2(boxes.back().x0, boxes.back().y0, boxes.back().x1,
                           boxes.back().y1));
    }
    const FreeSpace space(zones, 2);
    // Grid-aligned ends (so that the grid search starts exactly there).
    const Eigen::Vector2d a(0, 0), b(10, 4 + trial * 0.5);
    const double exact = Distance(space, a, b);
    const double grid = GridDistance(boxes, a, b, h, 180);
    ASSERT_TRUE(std::isfinite(exact)) << trial;
    EXPECT_LE(exact, grid + 0.01) << trial;          // no grid path is shorter
    EXPECT_GE(exact * 1.03 + 2 * h, grid) << trial;  // and it is attainable
    EXPECT_NEAR(exact, Distance(space, b, a), 1e-9) << trial;  // symmetric
    EXPECT_GE(exact, (a - b).norm() - 1e-12);
    detours += exact > (a - b).norm() + 1e-9;
  }
  EXPECT_GT(detours, 0);  // some cases do bend around boxes
}

}  // namespace
}  // namespace vigil

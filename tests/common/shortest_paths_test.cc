// Dijkstra on a dense graph (lib/common/shortest_paths.h) against
// Floyd-Warshall on random graphs, its paths, its early stop and its lazy
// edges; the dot product and norms of lib/common/vector_norms.h.
#include "common/shortest_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "common/vector_norms.h"

namespace vigil::internal {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A random symmetric graph on n nodes, about half the edges missing.
std::vector<double> RandomGraph(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> length(0.5, 3.0);
  std::bernoulli_distribution present(0.5);
  std::vector<double> edges(n * n, kInfinity);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (present(rng)) edges[i * n + j] = edges[j * n + i] = length(rng);
    }
  }
  return edges;
}

std::vector<double> FloydWarshall(std::vector<double> d, int n) {
  for (int i = 0; i < n; ++i) d[i * n + i] = 0.0;
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        d[i * n + j] = std::min(d[i * n + j], d[i * n + k] + d[k * n + j]);
      }
    }
  }
  return d;
}

TEST(ShortestPaths, LengthsAndPathsMatchFloydWarshall) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const int n = 12;
    const std::vector<double> edges = RandomGraph(n, seed);
    const std::vector<double> reference = FloydWarshall(edges, n);
    for (int source = 0; source < n; ++source) {
      const ShortestPathTree tree = ShortestPaths(
          n, source, -1, [&](int i, int k) { return edges[i * n + k]; });
      for (int target = 0; target < n; ++target) {
        const double expected = reference[source * n + target];
        const std::vector<int> path = PathTo(tree, target);
        if (expected == kInfinity) {
          EXPECT_EQ(tree.distance[target], kInfinity);
          EXPECT_TRUE(path.empty());
          continue;
        }
        EXPECT_NEAR(tree.distance[target], expected, 1e-12);
        // The path runs from source to target along edges of that length.
        ASSERT_FALSE(path.empty());
        EXPECT_EQ(path.front(), source);
        EXPECT_EQ(path.back(), target);
        double length = 0.0;
        for (size_t s = 1; s < path.size(); ++s) {
          length += edges[path[s - 1] * n + path[s]];
        }
        EXPECT_NEAR(length, expected, 1e-12) << seed << " " << source;
      }
    }
  }
}

// A line 0 - 1 - 2 - 3: with target 1 the search ends once 1 is final, and
// edges are asked only from final nodes to nodes that are not.
TEST(ShortestPaths, StopsAtTheTargetAndAsksOnlyUsefulEdges) {
  const int n = 4;
  std::vector<bool> final_node(n, false);
  int asked = 0;
  const auto edge = [&](int i, int k) {
    ++asked;
    EXPECT_FALSE(final_node[k]) << i << "->" << k;
    final_node[i] = true;
    return std::abs(i - k) == 1 ? 1.0 : kInfinity;
  };
  const ShortestPathTree tree = ShortestPaths(n, 0, 1, edge);
  EXPECT_EQ(asked, n - 1);  // only from node 0
  EXPECT_EQ(tree.distance[1], 1.0);
  EXPECT_EQ(tree.distance[2], kInfinity);  // never reached from 1
  EXPECT_EQ(PathTo(tree, 1), (std::vector<int>{0, 1}));
  EXPECT_TRUE(PathTo(tree, 3).empty());
}

TEST(VectorNorms, DotAndNorms) {
  const std::vector<double> a = {3.0, 4.0, 0.0};
  const std::vector<double> b = {1.0, -2.0, 7.0};
  EXPECT_EQ(Dot(a, b), -5.0);
  EXPECT_EQ(SquaredNorm(a), 25.0);
  EXPECT_EQ(Norm(a), 5.0);
  EXPECT_EQ(Norm(std::vector<double>{}), 0.0);
}

}  // namespace
}  // namespace vigil::internal

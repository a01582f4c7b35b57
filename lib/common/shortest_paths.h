// Shortest paths on a small dense graph, such as the visibility graph of a
// few points and the vertices of convex zones (initial repair's detours,
// the meeting search's free-space distances).
#ifndef VIGIL_COMMON_SHORTEST_PATHS_H_
#define VIGIL_COMMON_SHORTEST_PATHS_H_

#include <algorithm>
#include <limits>
#include <vector>

namespace vigil::internal {

struct ShortestPathTree {
  std::vector<double> distance;  // from the source; +infinity: unreachable
  std::vector<int> previous;     // the node before, on a shortest path; -1
};

// Dijkstra from `source` on nodes 0..n-1, edge(i, k) the length of the
// edge from i to k (+infinity: none), asked only from a node once its
// distance is final to a node whose distance is not, so that an expensive
// test (a segment against zones) runs only where it can matter.  Stops once
// `target` is final (-1: once every reachable node is).  O(n^2): for
// graphs of up to a few hundred nodes, where a heap gains nothing.
template <class Edge>
ShortestPathTree ShortestPaths(int n, int source, int target, Edge&& edge) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  ShortestPathTree tree{std::vector<double>(n, kInfinity),
                        std::vector<int>(n, -1)};
  std::vector<bool> done(n, false);
  tree.distance[source] = 0.0;
  for (int round = 0; round < n; ++round) {
    int i = -1;
    for (int k = 0; k < n; ++k) {
      if (!done[k] && (i < 0 || tree.distance[k] < tree.distance[i])) i = k;
    }
    if (i < 0 || tree.distance[i] == kInfinity || i == target) break;
    done[i] = true;
    for (int k = 0; k < n; ++k) {
      if (done[k]) continue;
      const double length = edge(i, k);
      if (length == kInfinity) continue;
      const double d = tree.distance[i] + length;
      if (d < tree.distance[k]) tree.distance[k] = d, tree.previous[k] = i;
    }
  }
  return tree;
}

// The nodes of the shortest path from the tree's source to `target`, in
// order; empty when target is unreachable.
inline std::vector<int> PathTo(const ShortestPathTree& tree, int target) {
  std::vector<int> path;
  if (tree.distance[target] == std::numeric_limits<double>::infinity()) {
    return path;
  }
  for (int i = target; i >= 0; i = tree.previous[i]) path.push_back(i);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace vigil::internal

#endif  // VIGIL_COMMON_SHORTEST_PATHS_H_

// Zone-avoiding path lengths on a visibility graph (see free_space.h).
#include "secure/free_space.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "common/shortest_paths.h"
#include "constraints/builtin_kind.h"
#include "constraints/segment_zone_clip.h"
#include "vigil/constraints.h"

namespace vigil::internal {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// x is in the open zone: n_k . x < b_k for every face.
bool Inside(const ConvexZone& zone, const FreeSpace::Point& x) {
  for (int k = 0; k < zone.num_faces(); ++k) {
    if (!(zone.normals()[k].dot(x) < zone.offsets()[k])) return false;
  }
  return true;
}

}  // namespace

FreeSpace::FreeSpace(const Problem& problem) : dimension_(problem.dimension()) {
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const auto* zone = internal::KindIf<ZoneSpec>(problem.constraint(c));
    if (zone != nullptr) {
      zones_.push_back(zone->zone().Inflated(zone->options().margin));
    }
  }
  BuildGraph();
}

FreeSpace::FreeSpace(std::vector<ConvexZone> zones, int dimension)
    : dimension_(dimension), zones_(std::move(zones)) {
  BuildGraph();
}

void FreeSpace::BuildGraph() {
  if (dimension_ != 2) return;
  for (const ConvexZone& zone : zones_) {
    for (const Eigen::Vector2d& v :
         zone.Inflated(kClearance).PolygonVertices()) {
      const Eigen::VectorXd vertex = v;
      if (Free(vertex)) vertices_.push_back(vertex);
    }
  }
  if (num_vertices() > kMaxVertices) {
    vertices_.clear();
    return;
  }
  const int n = num_vertices();
  between_.assign(static_cast<size_t>(n) * n, kInfinity);
  for (int i = 0; i < n; ++i) {
    between_[i * n + i] = 0.0;
    for (int j = i + 1; j < n; ++j) {
      if (SegmentFree(vertices_[i], vertices_[j])) {
        between_[i * n + j] = between_[j * n + i] =
            (vertices_[i] - vertices_[j]).norm();
      }
    }
  }
  // The edges, then the shortest paths from each vertex along them.
  const std::vector<double> edges = between_;
  for (int i = 0; i < n; ++i) {
    const ShortestPathTree tree = ShortestPaths(
        n, i, -1, [&](int from, int to) { return edges[from * n + to]; });
    std::copy(tree.distance.begin(), tree.distance.end(),
              between_.begin() + static_cast<std::ptrdiff_t>(i) * n);
  }
}

bool FreeSpace::Free(const Point& x) const {
  for (const ConvexZone& zone : zones_) {
    if (Inside(zone, x)) return false;
  }
  return true;
}

bool FreeSpace::SegmentFree(const Point& a, const Point& b) const {
  for (const ConvexZone& zone : zones_) {
    if (SegmentMeetsOpenZone(zone, a, b)) return false;
  }
  return true;
}

FreeSpace::Source FreeSpace::From(const Eigen::VectorXd& point) const {
  const int n = num_vertices();
  Source source{point, std::vector<double>(n, kInfinity)};
  for (int i = 0; i < n; ++i) {
    if (!SegmentFree(point, vertices_[i])) continue;
    const double first = (point - vertices_[i]).norm();
    for (int j = 0; j < n; ++j) {
      source.to_vertex[j] =
          std::min(source.to_vertex[j], first + between_[i * n + j]);
    }
  }
  return source;
}

double FreeSpace::Distance(const Source& source, const Point& x) const {
  if (!Free(x)) return kInfinity;
  if (SegmentFree(source.point, x)) return (source.point - x).norm();
  double best = kInfinity;
  for (int j = 0; j < num_vertices(); ++j) {
    if (source.to_vertex[j] + (vertices_[j] - x).norm() < best &&
        SegmentFree(vertices_[j], x)) {
      best = source.to_vertex[j] + (vertices_[j] - x).norm();
    }
  }
  return best;
}

}  // namespace vigil::internal

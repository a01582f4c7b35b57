#include "render/zone_outline.h"

#include <Eigen/Dense>
#include <algorithm>

namespace vigil::internal {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a,
             const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Vertices of a 3-D zone closed by a large box, projected to x-y.
std::vector<Eigen::Vector2d> ProjectedVertices(const ConvexZone& zone,
                                               const Eigen::Vector2d& low,
                                               const Eigen::Vector2d& high) {
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets;
  for (int k = 0; k < zone.num_faces(); ++k) {
    normals.emplace_back(zone.normals()[k]);
    offsets.push_back(zone.offsets()[k]);
  }
  // Close unbounded zones: a box far beyond the figure (clipped later).
  const double big = 1e3 * (1.0 + (high - low).norm());
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      normals.push_back(n);
      offsets.push_back(big);
    }
  }
  const int f = static_cast<int>(normals.size());
  std::vector<Eigen::Vector2d> points;
  for (int a = 0; a < f; ++a) {
    for (int b = a + 1; b < f; ++b) {
      for (int c = b + 1; c < f; ++c) {
        Eigen::Matrix3d m;
        m << normals[a].transpose(), normals[b].transpose(),
            normals[c].transpose();
        const Eigen::FullPivLU<Eigen::Matrix3d> lu(m);
        if (!lu.isInvertible()) continue;
        const Eigen::Vector3d p =
            lu.solve(Eigen::Vector3d(offsets[a], offsets[b], offsets[c]));
        bool inside = true;
        for (int k = 0; k < f && inside; ++k) {
          inside = normals[k].dot(p) <= offsets[k] + 1e-9 * (1 + big);
        }
        if (inside) points.emplace_back(p.x(), p.y());
      }
    }
  }
  return points;
}

}  // namespace

std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

std::vector<Eigen::Vector2d> ClipToBox(std::vector<Eigen::Vector2d> polygon,
                                       const Eigen::Vector2d& low,
                                       const Eigen::Vector2d& high) {
  // Each box side as: keep points with sign * p[axis] <= sign * limit.
  const struct {
    int axis;
    double sign, limit;
  } sides[] = {
      {0, -1, -low.x()}, {0, 1, high.x()}, {1, -1, -low.y()}, {1, 1, high.y()}};
  for (const auto& side : sides) {
    if (polygon.empty()) break;
    std::vector<Eigen::Vector2d> out;
    for (size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector2d& a = polygon[i];
      const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
      const double da = side.sign * a[side.axis] - side.limit;
      const double db = side.sign * b[side.axis] - side.limit;
      if (da <= 0) out.push_back(a);
      if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
        out.push_back(a + (da / (da - db)) * (b - a));
      }
    }
    polygon = std::move(out);
  }
  return polygon.size() >= 3 ? polygon : std::vector<Eigen::Vector2d>{};
}

std::vector<Eigen::Vector2d> ZoneOutline(const ConvexZone& zone,
                                         const Eigen::Vector2d& low,
                                         const Eigen::Vector2d& high) {
  std::vector<Eigen::Vector2d> outline =
      zone.dimension() == 2 ? zone.PolygonVertices()
                            : ConvexHull(ProjectedVertices(zone, low, high));
  return ClipToBox(std::move(outline), low, high);
}

}  // namespace vigil::internal

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "vigil/geometry.h"

namespace vigil {
namespace {

void CheckDimension(int dimension, const char* what) {
  if (dimension != 2 && dimension != 3) {
    throw std::invalid_argument(std::string(what) + ": dimension " +
                                std::to_string(dimension) +
                                " (must be 2 or 3)");
  }
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Distinct points (duplicates within `tol` dropped), keeping first copies.
std::vector<Eigen::Vector2d> DistinctPoints(
    const std::vector<Eigen::Vector2d>& points, double tol) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& p : points) {
    const bool seen = std::any_of(out.begin(), out.end(), [&](const auto& q) {
      return (p - q).norm() <= tol;
    });
    if (!seen) out.push_back(p);
  }
  return out;
}

// Sorts the points by angle around their centroid: for points in convex
// position this recovers the counter-clockwise cyclic order from any input
// order.
void SortCounterClockwise(std::vector<Eigen::Vector2d>* points) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& p : *points) centroid += p;
  centroid /= static_cast<double>(points->size());
  std::stable_sort(points->begin(), points->end(),
                   [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
                     const Eigen::Vector2d da = a - centroid;
                     const Eigen::Vector2d db = b - centroid;
                     return std::atan2(da.y(), da.x()) <
                            std::atan2(db.y(), db.x());
                   });
}

// Sutherland-Hodgman: keeps the part of the CCW polygon with n . p <= b.
std::vector<Eigen::Vector2d> ClipByHalfplane(
    const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& n,
    double b) {
  std::vector<Eigen::Vector2d> out;
  const size_t count = polygon.size();
  for (size_t i = 0; i < count; ++i) {
    const Eigen::Vector2d& p = polygon[i];
    const Eigen::Vector2d& q = polygon[(i + 1) % count];
    const double fp = b - n.dot(p), fq = b - n.dot(q);
    if (fp >= 0.0) out.push_back(p);
    if ((fp >= 0.0) != (fq >= 0.0)) {
      out.push_back(p + (fp / (fp - fq)) * (q - p));
    }
  }
  return out;
}

// Intersections of pairs of face lines that satisfy every face (up to
// rounding): the vertices of a bounded 2-D zone.
std::vector<Eigen::Vector2d> FeasibleCorners(
    const std::vector<Eigen::VectorXd>& normals,
    const std::vector<double>& offsets) {
  std::vector<Eigen::Vector2d> corners;
  for (size_t i = 0; i < normals.size(); ++i) {
    for (size_t k = i + 1; k < normals.size(); ++k) {
      Eigen::Matrix2d a;
      a << normals[i].transpose(), normals[k].transpose();
      if (std::abs(a.determinant()) < 1e-12) continue;
      const Eigen::Vector2d p =
          a.partialPivLu().solve(Eigen::Vector2d(offsets[i], offsets[k]));
      bool inside = p.allFinite();
      for (size_t f = 0; f < normals.size() && inside; ++f) {
        const double slack = offsets[f] - normals[f].dot(p);
        inside = slack >= -1e-9 * (1.0 + p.norm());
      }
      if (inside) corners.push_back(p);
    }
  }
  return corners;
}

}  // namespace

ConvexZone ConvexZone::Box(const Eigen::VectorXd& min,
                           const Eigen::VectorXd& max) {
  CheckDimension(static_cast<int>(min.size()), "ConvexZone::Box");
  if (min.size() != max.size()) {
    throw std::invalid_argument("ConvexZone::Box: min and max differ in size");
  }
  if (!min.allFinite() || !max.allFinite()) {
    throw std::invalid_argument("ConvexZone::Box: non-finite corner");
  }
  if ((min.array() >= max.array()).any()) {
    throw std::invalid_argument(
        "ConvexZone::Box: min must be below max on every axis");
  }
  const int dim = static_cast<int>(min.size());
  std::vector<Eigen::VectorXd> normals;
  std::vector<double> offsets;
  for (int i = 0; i < dim; ++i) {
    normals.push_back(-Eigen::VectorXd::Unit(dim, i));
    offsets.push_back(-min[i]);
    normals.push_back(Eigen::VectorXd::Unit(dim, i));
    offsets.push_back(max[i]);
  }
  return Halfspaces(normals, offsets);
}

ConvexZone ConvexZone::Polygon(const std::vector<Eigen::Vector2d>& vertices) {
  for (const auto& v : vertices) {
    if (!v.allFinite()) {
      throw std::invalid_argument("ConvexZone::Polygon: non-finite vertex");
    }
  }
  double scale = 0.0;
  for (const auto& v : vertices)
    scale = std::max(scale, v.cwiseAbs().maxCoeff());
  const double tol = 1e-12 * std::max(scale, 1.0);
  std::vector<Eigen::Vector2d> points = DistinctPoints(vertices, tol);
  if (points.size() < 3) {
    throw std::invalid_argument(
        "ConvexZone::Polygon: needs at least 3 distinct vertices, got " +
        std::to_string(points.size()));
  }
  SortCounterClockwise(&points);
  const size_t count = points.size();
  double max_edge = 0.0;
  for (size_t i = 0; i < count; ++i) {
    max_edge = std::max(max_edge, (points[(i + 1) % count] - points[i]).norm());
  }
  const double turn_tol = 1e-10 * max_edge * max_edge;
  std::vector<Eigen::Vector2d> corners;  // vertices where the boundary turns
  for (size_t i = 0; i < count; ++i) {
    const Eigen::Vector2d& prev = points[(i + count - 1) % count];
    const Eigen::Vector2d& next = points[(i + 1) % count];
    const double turn = Cross(points[i] - prev, next - points[i]);
    if (turn < -turn_tol) {
      throw std::invalid_argument(
          "ConvexZone::Polygon: vertices are not convex (vertex " +
          std::to_string(i) + " of the angle-sorted list turns clockwise)");
    }
    if (turn > turn_tol) corners.push_back(points[i]);
  }
  if (corners.size() < 3) {
    throw std::invalid_argument(
        "ConvexZone::Polygon: vertices are collinear (zero area)");
  }
  std::vector<Eigen::VectorXd> normals;
  std::vector<double> offsets;
  for (size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector2d& p = corners[i];
    const Eigen::Vector2d edge = corners[(i + 1) % corners.size()] - p;
    const Eigen::Vector2d n(edge.y(), -edge.x());  // outward for CCW order
    normals.push_back(n);
    offsets.push_back(n.dot(p));
  }
  return Halfspaces(normals, offsets);
}

ConvexZone ConvexZone::Halfspaces(const std::vector<Eigen::VectorXd>& normals,
                                  const std::vector<double>& offsets) {
  if (normals.empty()) {
    throw std::invalid_argument("ConvexZone::Halfspaces: no faces");
  }
  if (normals.size() != offsets.size()) {
    throw std::invalid_argument(
        "ConvexZone::Halfspaces: " + std::to_string(normals.size()) +
        " normals but " + std::to_string(offsets.size()) + " offsets");
  }
  ConvexZone zone;
  zone.dimension_ = static_cast<int>(normals.front().size());
  CheckDimension(zone.dimension_, "ConvexZone::Halfspaces");
  for (size_t k = 0; k < normals.size(); ++k) {
    const std::string face =
        "ConvexZone::Halfspaces: face " + std::to_string(k);
    if (normals[k].size() != zone.dimension_) {
      throw std::invalid_argument(face + ": normal has the wrong dimension");
    }
    const double length = normals[k].norm();
    if (!std::isfinite(length) || !std::isfinite(offsets[k])) {
      throw std::invalid_argument(face + ": non-finite normal or offset");
    }
    if (!(length > 0.0)) {
      throw std::invalid_argument(face + ": zero normal");
    }
    zone.normals_.push_back(normals[k] / length);
    zone.offsets_.push_back(offsets[k] / length);
  }
  return zone;
}

double ConvexZone::Depth(const Eigen::VectorXd& p) const {
  if (p.size() != dimension_) {
    throw std::invalid_argument(
        "ConvexZone::Depth: point has " + std::to_string(p.size()) +
        " coordinates, zone has dimension " + std::to_string(dimension_));
  }
  double depth = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < offsets_.size(); ++k) {
    depth = std::min(depth, offsets_[k] - normals_[k].dot(p));
  }
  return depth;
}

ConvexZone ConvexZone::Inflated(double margin) const {
  ConvexZone zone = *this;
  for (double& b : zone.offsets_) b += margin;
  return zone;
}

std::vector<Eigen::Vector2d> ConvexZone::PolygonVertices() const {
  if (dimension_ != 2) {
    throw std::invalid_argument("ConvexZone::PolygonVertices: zone is not 2-D");
  }
  // Clip box: beyond every face offset and every vertex (pairwise face
  // intersection inside the zone), so bounded zones come out exact.
  double reach = 1e3;
  for (double b : offsets_) reach = std::max(reach, 10.0 * std::abs(b));
  for (const Eigen::Vector2d& v : FeasibleCorners(normals_, offsets_)) {
    reach = std::max(reach, 2.0 * v.cwiseAbs().maxCoeff());
  }
  std::vector<Eigen::Vector2d> polygon = {
      {-reach, -reach}, {reach, -reach}, {reach, reach}, {-reach, reach}};
  for (size_t k = 0; k < offsets_.size() && !polygon.empty(); ++k) {
    polygon = ClipByHalfplane(polygon, normals_[k], offsets_[k]);
  }
  const double tol = 1e-12 * reach;
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : polygon) {
    if (out.empty() || (p - out.back()).norm() > tol) out.push_back(p);
  }
  while (out.size() > 1 && (out.front() - out.back()).norm() <= tol) {
    out.pop_back();
  }
  return out;
}

}  // namespace vigil

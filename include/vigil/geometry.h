// Convex zones: intersections of open half-spaces.
#ifndef VIGIL_GEOMETRY_H_
#define VIGIL_GEOMETRY_H_

#include <Eigen/Core>
#include <vector>

namespace vigil {

// A convex zone {p : n_k . p < b_k for all k}.  Normals are stored with unit
// length (offsets scaled to match), so b_k - n_k . p is the distance from p
// to face k's plane.
class ConvexZone {
 public:
  // Axis-aligned box min < p < max (2-D or 3-D); faces x-, x+, y-, y+(, z-,
  // z+).  Throws std::invalid_argument unless min < max on every axis.
  static ConvexZone Box(const Eigen::VectorXd& min, const Eigen::VectorXd& max);
  // 2-D convex polygon, vertices in any order (CCW, CW or shuffled;
  // duplicates and mid-edge vertices are dropped).  Throws
  // std::invalid_argument when fewer than 3 distinct vertices, collinear, or
  // not convex.
  static ConvexZone Polygon(const std::vector<Eigen::Vector2d>& vertices);
  // General half-spaces n_k . p < b_k, stored as n_k/|n_k|, b_k/|n_k|.
  // Throws std::invalid_argument on no faces, mismatched sizes or
  // dimensions, zero or non-finite normals.
  static ConvexZone Halfspaces(const std::vector<Eigen::VectorXd>& normals,
                               const std::vector<double>& offsets);

  int dimension() const { return dimension_; }
  int num_faces() const { return static_cast<int>(offsets_.size()); }
  const std::vector<Eigen::VectorXd>& normals() const { return normals_; }
  const std::vector<double>& offsets() const { return offsets_; }

  // min_k (b_k - n_k . p): inside (> 0) it is the distance to the boundary.
  // Throws std::invalid_argument if p has the wrong dimension.
  double Depth(const Eigen::VectorXd& p) const;
  bool Contains(const Eigen::VectorXd& p) const { return Depth(p) > 0.0; }
  // The same zone grown by `margin` on every face.
  ConvexZone Inflated(double margin) const;
  // For 2-D zones: the polygon's vertices counter-clockwise, clipped to a
  // large box when the zone is unbounded (exact when bounded); empty for an
  // empty zone.  Throws std::invalid_argument for a 3-D zone.
  std::vector<Eigen::Vector2d> PolygonVertices() const;

 private:
  int dimension_ = 2;
  std::vector<Eigen::VectorXd> normals_;
  std::vector<double> offsets_;
};

}  // namespace vigil

#endif  // VIGIL_GEOMETRY_H_

// Path lengths that avoid a problem's forbidden zones, for the meeting
// search's reachability test.
//
// 2-D: the shortest path between two points among convex polygonal zones
// bends only at zone vertices, so it is the shortest path on the
// visibility graph of the points and the vertices.  The vertices are those
// of each zone grown by its margin plus kClearance (so that paths along
// them stay off the grown zone), segments are tested against the zones
// grown by their margin (open sets: touching is allowed).  3-D, or more
// than kMaxVertices vertices: only straight segments count (a conservative
// length: +infinity when the segment meets a zone).
#ifndef VIGIL_SECURE_FREE_SPACE_H_
#define VIGIL_SECURE_FREE_SPACE_H_

#include <Eigen/Core>
#include <vector>

#include "vigil/geometry.h"
#include "vigil/problem.h"

namespace vigil::internal {

class FreeSpace {
 public:
  static constexpr double kClearance = 1e-6;  // m, beyond each zone's margin
  static constexpr int kMaxVertices = 400;    // visibility graph size cap

  // The zones of the problem's ZoneConstraints, grown by their margins.
  explicit FreeSpace(const Problem& problem);
  FreeSpace(std::vector<ConvexZone> zones, int dimension);

  // Shortest lengths from a point to every graph vertex (2-D), so that
  // Distance() from the same point costs one visibility scan.
  struct Source {
    Eigen::VectorXd point;
    std::vector<double> to_vertex;
  };
  Source From(const Eigen::VectorXd& point) const;

  using Point = Eigen::Ref<const Eigen::VectorXd>;
  // Length of the shortest path from the source to x that stays out of
  // every zone; +infinity when x is inside a zone or there is none.  No
  // allocation.
  double Distance(const Source& source, const Point& x) const;

  // x is outside every (grown) zone.
  bool Free(const Point& x) const;
  // The segment a-b misses the interior of every (grown) zone.
  bool SegmentFree(const Point& a, const Point& b) const;

  int num_vertices() const { return static_cast<int>(vertices_.size()); }

 private:
  void BuildGraph();

  int dimension_;
  std::vector<ConvexZone> zones_;
  std::vector<Eigen::VectorXd> vertices_;
  // All-pairs shortest path lengths between vertices (row-major).
  std::vector<double> between_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SECURE_FREE_SPACE_H_

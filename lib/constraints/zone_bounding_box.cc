#include "constraints/zone_bounding_box.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace vigil::internal {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Faces n . p <= b: the zone's, inflated, then the clip box's.
struct Faces {
  std::vector<Eigen::VectorXd> normals;
  std::vector<double> offsets;
};

Faces ClippedFaces(const ConvexZone& zone, double inflate, double clip) {
  Faces faces;
  faces.normals = zone.normals();
  for (double b : zone.offsets()) faces.offsets.push_back(b + inflate);
  for (int i = 0; i < zone.dimension(); ++i) {
    for (double sign : {-1.0, 1.0}) {
      Eigen::VectorXd n = Eigen::VectorXd::Zero(zone.dimension());
      n[i] = sign;
      faces.normals.push_back(n);
      faces.offsets.push_back(clip);
    }
  }
  return faces;
}

bool SatisfiesAll(const Faces& faces, const Eigen::VectorXd& p) {
  if (!p.allFinite()) return false;
  const double tol = 1e-9 * (1.0 + p.cwiseAbs().maxCoeff());
  for (size_t f = 0; f < faces.normals.size(); ++f) {
    if (faces.normals[f].dot(p) > faces.offsets[f] + tol) return false;
  }
  return true;
}

// Calls visit(vertex) for each feasible intersection of `dim` faces.
template <class Visit>
void ForEachVertex(const Faces& faces, int dim, Visit&& visit) {
  const int count = static_cast<int>(faces.normals.size());
  std::array<int, 3> pick{};
  Eigen::MatrixXd a(dim, dim);
  Eigen::VectorXd b(dim);
  // Iterates over increasing index tuples pick[0] < ... < pick[dim-1].
  for (int i = 0; i < dim; ++i) pick[i] = i;
  while (pick[0] <= count - dim) {
    for (int r = 0; r < dim; ++r) {
      a.row(r) = faces.normals[pick[r]].transpose();
      b[r] = faces.offsets[pick[r]];
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
    if (lu.isInvertible()) {
      const Eigen::VectorXd p = lu.solve(b);
      if (SatisfiesAll(faces, p)) visit(p);
    }
    int r = dim - 1;
    while (r >= 0 && pick[r] == count - dim + r) --r;
    if (r < 0) break;
    ++pick[r];
    for (int k = r + 1; k < dim; ++k) pick[k] = pick[k - 1] + 1;
  }
}

// Extremes of the vertices of the zone clipped to |p_i| <= clip; `any` is
// false when the clipped zone is empty.
BoundingBox ClippedBox(const ConvexZone& zone, double inflate, double clip,
                       bool* any) {
  const int dim = zone.dimension();
  BoundingBox box;
  box.lo.fill(kInfinity);
  box.hi.fill(-kInfinity);
  *any = false;
  ForEachVertex(ClippedFaces(zone, inflate, clip), dim,
                [&](const Eigen::VectorXd& p) {
                  *any = true;
                  for (int i = 0; i < dim; ++i) {
                    box.lo[i] = std::min(box.lo[i], p[i]);
                    box.hi[i] = std::max(box.hi[i], p[i]);
                  }
                });
  return box;
}

}  // namespace

// An extreme that moves when the clip box doubles is unbounded: the largest
// p_i over the zone clipped at C, g(C), is concave and nondecreasing in C,
// so g(C) = g(2 C) implies g is constant beyond C (the true extreme).  A
// side that only a bounded zone's far vertex makes move (a needle longer
// than C) is reported infinite too, which is safe for a broad phase.
BoundingBox ZoneBoundingBox(const ConvexZone& zone, double inflate) {
  const int dim = zone.dimension();
  double clip = 1e6;
  for (double b : zone.offsets()) {
    clip = std::max(clip, 1e3 * (std::abs(b) + std::abs(inflate)));
  }
  bool any = false, any_far = false;
  BoundingBox box = ClippedBox(zone, inflate, clip, &any);
  const BoundingBox far = ClippedBox(zone, inflate, 2.0 * clip, &any_far);
  const double tol = 1e-9 * clip;
  for (int i = 0; i < 3; ++i) {
    const bool open = !any || i >= dim;
    if (open || far.lo[i] < box.lo[i] - tol) box.lo[i] = -kInfinity;
    if (open || far.hi[i] > box.hi[i] + tol) box.hi[i] = kInfinity;
  }
  return box;
}

}  // namespace vigil::internal

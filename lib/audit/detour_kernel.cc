// Candidates of the shortest detour: the segment, facet-plane minimisers
// (3-D) and clamped edge-line minimisers.  See detour_kernel.h for why they
// contain the exact minimiser.
#include "audit/detour_kernel.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace vigil::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

template <int kDim>
class DetourSearch {
 public:
  using Vec = DetourVector<kDim>;

  DetourSearch(const ConvexZone& zone, const Vec& p1, const Vec& p2)
      : zone_(zone), p1_(p1), p2_(p2) {
    double scale = std::max(p1.template lpNorm<Eigen::Infinity>(),
                            p2.template lpNorm<Eigen::Infinity>());
    for (double b : zone.offsets()) scale = std::max(scale, std::abs(b));
    // Membership slack: rounding in the candidates' coordinates, not
    // geometry (a point this far outside a face counts as on it); relative,
    // so that the kernel is scale-invariant from 1e-6 m to 1e6 m.
    tol_ = 1e-11 * std::max(scale, std::numeric_limits<double>::min());
    best_.length = kInf;
  }

  DetourSolution<kDim> Run() {
    if (SegmentMeetsZone()) return best_;
    if constexpr (kDim == 2) {
      for (int k = 0; k < zone_.num_faces(); ++k) FaceLine2d(k);
    } else {
      for (int k = 0; k < zone_.num_faces(); ++k) FacetPlane(k);
      for (int j = 0; j < zone_.num_faces(); ++j) {
        for (int k = j + 1; k < zone_.num_faces(); ++k) EdgeLine3d(j, k);
      }
    }
    return best_;
  }

 private:
  Eigen::Map<const Vec> normal(int k) const {
    return Eigen::Map<const Vec>(zone_.normals()[k].data());
  }
  double offset(int k) const { return zone_.offsets()[k]; }

  // Intersects [*lo, *hi] with {s : a + s u satisfies every face but skip_a
  // and skip_b}; false when empty even with the slack tol_.  The interval
  // returned is the exact one (no slack), collapsed to its midpoint when
  // only the slack made it nonempty (a line touching a vertex).
  bool ClipLine(const Vec& a, const Vec& u, int skip_a, int skip_b, double* lo,
                double* hi) const {
    const double parallel = 1e-13 * u.norm();
    double lo_slack = *lo, hi_slack = *hi;
    for (int i = 0; i < zone_.num_faces(); ++i) {
      if (i == skip_a || i == skip_b) continue;
      const double alpha = normal(i).dot(u);
      const double slack = offset(i) - normal(i).dot(a);
      if (std::abs(alpha) <= parallel) {
        if (slack + tol_ < 0.0) return false;
        continue;
      }
      if (alpha > 0.0) {
        *hi = std::min(*hi, slack / alpha);
        hi_slack = std::min(hi_slack, (slack + tol_) / alpha);
      } else {
        *lo = std::max(*lo, slack / alpha);
        lo_slack = std::max(lo_slack, (slack + tol_) / alpha);
      }
      if (lo_slack > hi_slack) return false;
    }
    if (*lo > *hi) *lo = *hi = 0.5 * (*lo + *hi);
    return true;
  }

  bool SegmentMeetsZone() {
    const Vec u = p2_ - p1_;
    double lo = 0.0, hi = 1.0;
    if (!ClipLine(p1_, u, -1, -1, &lo, &hi)) return false;
    best_.point = p1_ + std::clamp(lo, 0.0, 1.0) * u;
    best_.length = u.norm();
    best_.on_segment = true;
    return true;
  }

  void Consider(const Vec& x) {
    const double length = (x - p1_).norm() + (x - p2_).norm();
    if (length < best_.length) {
      best_.length = length;
      best_.point = x;
    }
  }

  // min of f over the line a + s u (u unit), s clamped to [lo, hi]: unroll
  // p2 about the line into p1's half-plane opposite; the straight path
  // crosses the line at s1 + (s2 - s1) r1 / (r1 + r2).
  void LineMinimum(const Vec& a, const Vec& u, double lo, double hi) {
    const double s1 = u.dot(p1_ - a), s2 = u.dot(p2_ - a);
    const double r1 = (p1_ - a - s1 * u).norm();
    const double r2 = (p2_ - a - s2 * u).norm();
    const double s = r1 + r2 > 0.0 ? s1 + (s2 - s1) * (r1 / (r1 + r2)) : s1;
    Consider(a + std::clamp(s, lo, hi) * u);
  }

  // 2-D: face k's line, clipped by the other faces.
  void FaceLine2d(int k) {
    const Vec n = normal(k);
    const Vec u(-n[1], n[0]);
    const Vec a = p1_ - (n.dot(p1_) - offset(k)) * n;
    double lo = -kInf, hi = kInf;
    if (ClipLine(a, u, k, -1, &lo, &hi)) LineMinimum(a, u, lo, hi);
  }

  // 3-D: the minimiser of f over face k's plane (reflection of the farther
  // focus through the plane), kept when it lies in the facet.
  void FacetPlane(int k) {
    const Vec n = normal(k);
    const double d1 = n.dot(p1_) - offset(k), d2 = n.dot(p2_) - offset(k);
    const Vec c1 = p1_ - d1 * n, c2 = p2_ - d2 * n;
    const double w = std::abs(d1) + std::abs(d2);
    const Vec x = w > 0.0 ? Vec(c1 + (c2 - c1) * (std::abs(d1) / w)) : c1;
    for (int i = 0; i < zone_.num_faces(); ++i) {
      if (i != k && normal(i).dot(x) > offset(i) + tol_) return;
    }
    Consider(x);
  }

  // 3-D: the line where face planes j and k meet, clipped by the others.
  void EdgeLine3d(int j, int k) {
    const Vec nj = normal(j), nk = normal(k);
    Vec u = nj.cross(nk);
    const double length = u.norm();
    if (length <= 1e-12) return;  // parallel planes: no edge
    u /= length;
    Eigen::Matrix<double, 3, 3> rows;
    rows << nj.transpose(), nk.transpose(), u.transpose();
    const Vec a =
        rows.partialPivLu().solve(Vec(offset(j), offset(k), u.dot(p1_)));
    double lo = -kInf, hi = kInf;
    if (ClipLine(a, u, j, k, &lo, &hi)) LineMinimum(a, u, lo, hi);
  }

  const ConvexZone& zone_;
  const Vec p1_, p2_;
  double tol_ = 0.0;
  DetourSolution<kDim> best_;
};

}  // namespace

template <int kDim>
DetourSolution<kDim> SolveDetour(const ConvexZone& zone,
                                 const DetourVector<kDim>& p1,
                                 const DetourVector<kDim>& p2) {
  return DetourSearch<kDim>(zone, p1, p2).Run();
}

template DetourSolution<2> SolveDetour<2>(const ConvexZone&,
                                          const DetourVector<2>&,
                                          const DetourVector<2>&);
template DetourSolution<3> SolveDetour<3>(const ConvexZone&,
                                          const DetourVector<3>&,
                                          const DetourVector<3>&);

}  // namespace vigil::internal

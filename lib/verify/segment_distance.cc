#include "verify/segment_distance.h"

#include <algorithm>
#include <cmath>

namespace vigil::internal {
namespace {

// min over s in [0, 1] of |w + s e|, given |w| and |w + e| measured from the
// raw inputs (so the endpoints are exact, not re-derived through e).
SegmentPoint ClosestToOrigin(double w_dot_e, double e_dot_e, double w_norm,
                             double end_norm, auto interior_norm) {
  SegmentPoint best{w_norm, 0.0};
  if (end_norm < best.distance) best = {end_norm, 1.0};
  if (e_dot_e > 0.0) {
    const double s = -w_dot_e / e_dot_e;
    if (s > 0.0 && s < 1.0) {
      const double d = interior_norm(s);
      if (d < best.distance) best = {d, s};
    }
  }
  return best;
}

}  // namespace

double Distance(const double* a, const double* b, int m) {
  double sum = 0.0;
  for (int i = 0; i < m; ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum);
}

SegmentPoint PointToSegment(const double* p, const double* a, const double* b,
                            int m) {
  // Offset w = a - p, direction e = b - a.
  double w_dot_e = 0.0, e_dot_e = 0.0;
  for (int i = 0; i < m; ++i) {
    const double e = b[i] - a[i];
    w_dot_e += (a[i] - p[i]) * e;
    e_dot_e += e * e;
  }
  return ClosestToOrigin(w_dot_e, e_dot_e, Distance(a, p, m), Distance(b, p, m),
                         [&](double s) {
                           double sum = 0.0;
                           for (int i = 0; i < m; ++i) {
                             const double x = a[i] + s * (b[i] - a[i]) - p[i];
                             sum += x * x;
                           }
                           return std::sqrt(sum);
                         });
}

SegmentPoint ClosestApproach(const double* a0, const double* a1,
                             const double* b0, const double* b1, int m) {
  // Relative position r(s) = w + s e with w = a0 - b0, e = (a1 - b1) - w.
  double w_dot_e = 0.0, e_dot_e = 0.0;
  for (int i = 0; i < m; ++i) {
    const double w = a0[i] - b0[i];
    const double e = (a1[i] - b1[i]) - w;
    w_dot_e += w * e;
    e_dot_e += e * e;
  }
  return ClosestToOrigin(w_dot_e, e_dot_e, Distance(a0, b0, m),
                         Distance(a1, b1, m), [&](double s) {
                           double sum = 0.0;
                           for (int i = 0; i < m; ++i) {
                             const double x = (a0[i] + s * (a1[i] - a0[i])) -
                                              (b0[i] + s * (b1[i] - b0[i]));
                             sum += x * x;
                           }
                           return std::sqrt(sum);
                         });
}

}  // namespace vigil::internal

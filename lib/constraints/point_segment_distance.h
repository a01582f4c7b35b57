// Distance from a point to a segment, on doubles or Jets.
#ifndef VIGIL_CONSTRAINTS_POINT_SEGMENT_DISTANCE_H_
#define VIGIL_CONSTRAINTS_POINT_SEGMENT_DISTANCE_H_

#include <algorithm>

#include "constraints/jet_scalar.h"

namespace vigil::internal {

// Parameter s in [0, 1] of the point of segment a + s (b - a) closest to p
// (all kDim doubles).  A zero-length segment gives s = 0.
template <int kDim>
double ClosestSegmentParameter(const double* a, const double* b,
                               const double* p) {
  double num = 0.0, den = 0.0;
  for (int i = 0; i < kDim; ++i) {
    const double d = b[i] - a[i];
    num += (p[i] - a[i]) * d;
    den += d * d;
  }
  if (!(den > 0.0)) return 0.0;
  return std::clamp(num / den, 0.0, 1.0);
}

// Distance from p to segment [a, b].  By the envelope theorem the closest
// parameter can be held fixed at its double value: the derivative of
// |a + s (b - a) - p| with respect to s vanishes at an interior minimum and
// s is locally constant at an end, so the Jacobian stays exact.
template <int kDim, typename T>
T PointSegmentDistance(const T* a, const T* b, const T* p) {
  double av[kDim], bv[kDim], pv[kDim];
  for (int i = 0; i < kDim; ++i) {
    av[i] = ScalarValue(a[i]);
    bv[i] = ScalarValue(b[i]);
    pv[i] = ScalarValue(p[i]);
  }
  const double s = ClosestSegmentParameter<kDim>(av, bv, pv);
  T diff[kDim];
  for (int i = 0; i < kDim; ++i) diff[i] = (1.0 - s) * a[i] + s * b[i] - p[i];
  return GuardedNorm<kDim>(diff);
}

}  // namespace vigil::internal

#endif  // VIGIL_CONSTRAINTS_POINT_SEGMENT_DISTANCE_H_

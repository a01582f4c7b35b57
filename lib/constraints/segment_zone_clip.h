// Whether a segment meets the open interior of a convex zone: shared by the
// solver's initial repair and the security part's free-space paths.
#ifndef VIGIL_CONSTRAINTS_SEGMENT_ZONE_CLIP_H_
#define VIGIL_CONSTRAINTS_SEGMENT_ZONE_CLIP_H_

#include <algorithm>

#include "vigil/geometry.h"

namespace vigil::internal {

// Does a + s (b - a), s in [0, 1], meet the open zone {n_k . x < c_k}?
// Cyrus-Beck: clips [0, 1] against every face.  a and b have the zone's
// dimension (any Eigen vector type).
template <class A, class B>
bool SegmentMeetsOpenZone(const ConvexZone& zone, const A& a, const B& b) {
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < zone.num_faces(); ++k) {
    const auto n = zone.normals()[k].head(a.size());
    const double nd = n.dot(b - a), r = zone.offsets()[k] - n.dot(a);
    if (nd == 0.0) {
      if (r <= 0.0) return false;
    } else if (nd > 0.0) {
      hi = std::min(hi, r / nd);
    } else {
      lo = std::max(lo, r / nd);
    }
    if (!(lo < hi)) return false;
  }
  return true;
}

}  // namespace vigil::internal

#endif  // VIGIL_CONSTRAINTS_SEGMENT_ZONE_CLIP_H_

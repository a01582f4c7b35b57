// Axis-aligned bounding box of a convex zone, for the zone constraint's
// broad phase.
#ifndef VIGIL_CONSTRAINTS_ZONE_BOUNDING_BOX_H_
#define VIGIL_CONSTRAINTS_ZONE_BOUNDING_BOX_H_

#include <array>

#include "vigil/geometry.h"

namespace vigil::internal {

// Per axis [lo, hi]; a side along which the zone is unbounded is +-infinity.
// An empty zone gets the infinite box too, so that a broad phase built on it
// never rejects anything on its own.
struct BoundingBox {
  std::array<double, 3> lo{}, hi{};
};

// The box of {p : n_k . p <= b_k + inflate for all k}: the extremes of the
// vertices found by intersecting every `dimension` faces (and faces of a
// large clip box), kept when they satisfy all faces.  A side that moves when
// the clip box doubles is unbounded (+-infinity), also when the zone runs
// to infinity at a slant.  Cost O(C(F + 2d, d) F), fine for zones of tens
// of faces; run once per zone.
BoundingBox ZoneBoundingBox(const ConvexZone& zone, double inflate);

}  // namespace vigil::internal

#endif  // VIGIL_CONSTRAINTS_ZONE_BOUNDING_BOX_H_

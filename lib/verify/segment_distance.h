// Exact distances between points and linearly moving points, written for the
// verifier only (it shares no code with the constraints' own terms).
#ifndef VIGIL_VERIFY_SEGMENT_DISTANCE_H_
#define VIGIL_VERIFY_SEGMENT_DISTANCE_H_

namespace vigil::internal {

// A distance and where along the segment (s in [0, 1]) it is attained.
struct SegmentPoint {
  double distance = 0.0;
  double s = 0.0;
};

// Euclidean distance |a - b| in dimension m.
double Distance(const double* a, const double* b, int m);

// Distance from p to the segment a -> b.
SegmentPoint PointToSegment(const double* p, const double* a, const double* b,
                            int m);

// Closest approach of two points moving linearly and simultaneously, one from
// a0 to a1 and the other from b0 to b1: min over s in [0, 1] of
// |(a0 + s (a1 - a0)) - (b0 + s (b1 - b0))|.
SegmentPoint ClosestApproach(const double* a0, const double* a1,
                             const double* b0, const double* b1, int m);

}  // namespace vigil::internal

#endif  // VIGIL_VERIFY_SEGMENT_DISTANCE_H_

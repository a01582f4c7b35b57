// Penetration depth of a point or a segment into a convex zone, on doubles
// or Jets.  The zone is given as flat arrays: `normals` (num_faces x kDim,
// unit length) and `offsets`; face k's depth at p is b_k - n_k . p.
#ifndef VIGIL_CONSTRAINTS_ZONE_DEPTH_H_
#define VIGIL_CONSTRAINTS_ZONE_DEPTH_H_

#include "constraints/jet_scalar.h"

namespace vigil::internal {

struct FlatZone {
  const double* normals = nullptr;
  const double* offsets = nullptr;
  int num_faces = 0;
};

// Which faces and parameter give the deepest point of a segment, and the
// weights that make the Jacobian exact (see PlanSegmentDepth).
struct SegmentDepthPlan {
  double s = 0.0;       // parameter of the deepest point, x(s) = (1-s)a + sb
  int face = 0;         // active face
  int other_face = -1;  // second face when the maximum is at a crossing
  double weight = 1.0;  // weight of `face`; `other_face` gets 1 - weight
};

// Deepest point of the segment [a, b] (kDim = dim doubles each):
// max over s in [0, 1] of f(s) = min_k (c_k + s e_k), with
// c_k = b_k - n_k . a and e_k = -n_k . (b - a).  f is concave and piecewise
// linear; we walk its breakpoints from s = 0 while its right slope is
// positive (at most num_faces steps, each O(num_faces)).
//
// The returned plan makes the value's Jacobian exact where the maximum is
// unique: a single active face at an end point, or at an interior crossing
// of a rising face i and a falling face k the linear-programming duals
// weight_i = -e_k / (e_i - e_k), weight_k = e_i / (e_i - e_k) (envelope
// theorem).  When a face parallel to the segment (e_k = 0) is active the
// maximum is a plateau: we take that face at the plateau's midpoint, so a
// segment crossing the zone is pushed out sideways, through that face.
SegmentDepthPlan PlanSegmentDepth(const FlatZone& zone, int dim,
                                  const double* a, const double* b);

// Index of the face of least depth at p (the face that is active in
// min_k (b_k - n_k . p)).
int ShallowestFace(const FlatZone& zone, int dim, const double* p);

// b_k - n_k . ((1 - s) a + s b) on doubles or Jets.
template <int kDim, typename T>
T FaceDepth(const FlatZone& zone, int k, double s, const T* a, const T* b) {
  const double* n = zone.normals + k * kDim;
  T depth = T(zone.offsets[k]);
  for (int i = 0; i < kDim; ++i) depth -= n[i] * ((1.0 - s) * a[i] + s * b[i]);
  return depth;
}

// Deepest penetration of the segment [a, b]: max_s min_k (b_k - n_k . x(s)).
template <int kDim, typename T>
T SegmentDepth(const FlatZone& zone, const T* a, const T* b) {
  double av[kDim], bv[kDim];
  for (int i = 0; i < kDim; ++i) {
    av[i] = ScalarValue(a[i]);
    bv[i] = ScalarValue(b[i]);
  }
  const SegmentDepthPlan plan = PlanSegmentDepth(zone, kDim, av, bv);
  T depth = FaceDepth<kDim>(zone, plan.face, plan.s, a, b);
  if (plan.other_face < 0) return depth;
  return plan.weight * depth +
         (1.0 - plan.weight) *
             FaceDepth<kDim>(zone, plan.other_face, plan.s, a, b);
}

// Depth of a point: min_k (b_k - n_k . p).
template <int kDim, typename T>
T PointDepth(const FlatZone& zone, const T* p) {
  double pv[kDim];
  for (int i = 0; i < kDim; ++i) pv[i] = ScalarValue(p[i]);
  return FaceDepth<kDim>(zone, ShallowestFace(zone, kDim, pv), 0.0, p, p);
}

}  // namespace vigil::internal

#endif  // VIGIL_CONSTRAINTS_ZONE_DEPTH_H_

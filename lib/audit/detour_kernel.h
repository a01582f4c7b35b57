// The geometry kernel of the audit: the shortest path from p1 to p2 through
// a closed convex polyhedron, min over x in P of |x - p1| + |x - p2|.
//
// Exact (up to rounding) for bounded and unbounded polyhedra, without
// sampling and without allocation (fixed-size Eigen types only), so that
// constraints can call it inside the solver's inner loops.  The argument
// (docs/reach-sets.md): f(x) = |x - p1| + |x - p2| is convex and coercive, so
// its minimum over P is attained.  Either the segment p1p2 meets P (minimum
// |p1 - p2|), or every minimiser lies on the boundary, in the relative
// interior of a face F of P.  If F is a facet (3-D), the minimiser is the
// unique minimiser of f over F's plane, which the reflection trick gives in
// closed form.  If F is an edge or a vertex, it is the minimiser of f over
// an edge's line clamped to the edge (f is convex along a line), which
// unrolling the two foci about the line gives in closed form.  Every edge of
// P is the part of some line {n_j . x = b_j, n_k . x = b_k} that satisfies
// the other faces (in 2-D, of some face line), so enumerating face lines
// (2-D) or pairs of face planes (3-D) and clipping each line by the other
// half-spaces covers every candidate.  Unbounded edges are rays or lines:
// their clipped intervals are infinite and the clamp handles them.
#ifndef VIGIL_AUDIT_DETOUR_KERNEL_H_
#define VIGIL_AUDIT_DETOUR_KERNEL_H_

#include <Eigen/Core>

#include "vigil/geometry.h"

namespace vigil::internal {

template <int kDim>
using DetourVector = Eigen::Matrix<double, kDim, 1>;

template <int kDim>
struct DetourSolution {
  // +infinity when the closed zone is empty (point is then unset).
  double length = 0.0;
  DetourVector<kDim> point;
  // True when the segment p1p2 meets the closed zone: length = |p1 - p2|.
  bool on_segment = false;
};

// min over closure(zone) of |x - p1| + |x - p2|.  zone.dimension() must be
// kDim (not checked here).
template <int kDim>
DetourSolution<kDim> SolveDetour(const ConvexZone& zone,
                                 const DetourVector<kDim>& p1,
                                 const DetourVector<kDim>& p2);

extern template DetourSolution<2> SolveDetour<2>(const ConvexZone&,
                                                 const DetourVector<2>&,
                                                 const DetourVector<2>&);
extern template DetourSolution<3> SolveDetour<3>(const ConvexZone&,
                                                 const DetourVector<3>&,
                                                 const DetourVector<3>&);

}  // namespace vigil::internal

#endif  // VIGIL_AUDIT_DETOUR_KERNEL_H_

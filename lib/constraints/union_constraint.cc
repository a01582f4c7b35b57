// UnionConstraint::Project: the nearest point of a union of sets is the
// nearest of the members' nearest points, and member t constrains term t
// only, so only the term nearest its member set moves.
#include <algorithm>

#include "vigil/constraint.h"

namespace vigil {

void UnionConstraint::Project(const double* v, double* z) const {
  if (z != v) std::copy(v, v + num_rows(), z);
  int nearest = -1;
  double nearest_gap = 0.0;
  for (int t = 0; t < num_terms(); ++t) {
    const double gap = MemberGap(t, z + row_offset(t));
    if (gap <= 0.0) return;
    if (nearest < 0 || gap < nearest_gap) nearest = t, nearest_gap = gap;
  }
  if (nearest < 0) return;
  double* member = z + row_offset(nearest);
  ProjectMember(nearest, member, member);
}

}  // namespace vigil

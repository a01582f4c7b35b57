#include <algorithm>
#include <array>
#include <cmath>

#include "constraints/argument_checks.h"
#include "constraints/dimension_dispatch.h"
#include "vigil/constraints.h"

namespace vigil {
namespace {

// D = q_a - q_b at one step; x = [q_a, q_b].
template <int kDim>
struct PairDifference {
  template <typename T>
  void operator()(const T* x, T* d) const {
    for (int i = 0; i < kDim; ++i) d[i] = x[i] - x[kDim + i];
  }
};

}  // namespace

MeetingConstraint::MeetingConstraint(std::string name, int dimension,
                                     int agent_a, int agent_b,
                                     StepWindow window, double distance)
    : BuiltinConstraint(std::move(name),
                        internal::CheckedDimension(dimension, "meeting"),
                        MeetingSpec{{agent_a, agent_b}, window, distance}) {
  for (int j = window.first; j <= window.last; ++j) {
    const std::array<PositionRef, 2> stencil = {PositionRef{agent_a, j},
                                                PositionRef{agent_b, j}};
    AddTerm(stencil, dimension);
  }
}

void MeetingConstraint::EvaluateTerm(int /*t*/, const double* x, double* d,
                                     double* jacobian) const {
  internal::EvaluateForDimension<PairDifference, 2, 1>(dimension(), x, d,
                                                       jacobian);
}

// Z is the union over steps of the balls {|d_j| <= distance}.  If some d_j
// is inside its ball, v is in Z; otherwise the nearest point of Z moves only
// the d_j nearest its ball (least |d_j| - distance), radially onto it.
void MeetingConstraint::Project(const double* v, double* z) const {
  const int dim = dimension();
  const int rows = num_rows();
  if (z != v) std::copy(v, v + rows, z);
  int closest = -1;
  double closest_norm = 0.0;
  for (int t = 0; t < num_terms(); ++t) {
    double norm2 = 0.0;
    for (int i = 0; i < dim; ++i) norm2 += z[t * dim + i] * z[t * dim + i];
    const double norm = std::sqrt(norm2);
    if (norm <= distance()) return;
    if (closest < 0 || norm < closest_norm) closest = t, closest_norm = norm;
  }
  if (closest < 0) return;
  const double scale = distance() / closest_norm;
  for (int i = 0; i < dim; ++i) z[closest * dim + i] *= scale;
}

}  // namespace vigil

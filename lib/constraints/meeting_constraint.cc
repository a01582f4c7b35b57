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

double Norm(int dim, const double* v) {
  double norm2 = 0.0;
  for (int i = 0; i < dim; ++i) norm2 += v[i] * v[i];
  return std::sqrt(norm2);
}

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

// Member j is the ball {|d_j| <= distance}: the gap is |d_j| - distance,
// and the projection scales d_j radially onto the ball.
double MeetingConstraint::MemberGap(int /*t*/, const double* v) const {
  return Norm(dimension(), v) - distance();
}

void MeetingConstraint::ProjectMember(int /*t*/, const double* v,
                                      double* z) const {
  const double norm = Norm(dimension(), v);
  const double scale = norm > distance() ? distance() / norm : 1.0;
  for (int i = 0; i < dimension(); ++i) z[i] = scale * v[i];
}

}  // namespace vigil

#include <array>
#include <cmath>

#include "constraints/argument_checks.h"
#include "constraints/dimension_dispatch.h"
#include "vigil/constraints.h"

namespace vigil {
namespace {

// D = q_j - q_{j-1} (Eq. 21); x = [q_{j-1}, q_j].
template <int kDim>
struct StepDifference {
  template <typename T>
  void operator()(const T* x, T* d) const {
    for (int i = 0; i < kDim; ++i) d[i] = x[kDim + i] - x[i];
  }
};

// Radial projection onto the ball |z| <= radius (Eq. 23).
void ProjectOntoBall(int dim, double radius, const double* v, double* z) {
  double norm2 = 0.0;
  for (int i = 0; i < dim; ++i) norm2 += v[i] * v[i];
  const double scale =
      norm2 > radius * radius ? radius / std::sqrt(norm2) : 1.0;
  for (int i = 0; i < dim; ++i) z[i] = scale * v[i];
}

}  // namespace

TravelBoundConstraint::TravelBoundConstraint(std::string name, int dimension,
                                             int agent, int horizon,
                                             double max_step)
    : BuiltinConstraint(std::move(name),
                        internal::CheckedDimension(dimension, "travel"),
                        TravelBoundSpec{agent, max_step}) {
  for (int j = 1; j <= horizon; ++j) {
    const std::array<PositionRef, 2> stencil = {PositionRef{agent, j - 1},
                                                PositionRef{agent, j}};
    AddTerm(stencil, dimension);
  }
}

void TravelBoundConstraint::EvaluateTerm(int /*t*/, const double* x, double* d,
                                         double* jacobian) const {
  internal::EvaluateForDimension<StepDifference, 2, 1>(dimension(), x, d,
                                                       jacobian);
}

void TravelBoundConstraint::ProjectTerm(int /*t*/, const double* v,
                                        double* z) const {
  ProjectOntoBall(dimension(), max_step(), v, z);
}

}  // namespace vigil

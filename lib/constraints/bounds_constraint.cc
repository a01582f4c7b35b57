#include <algorithm>
#include <array>
#include <stdexcept>

#include "constraints/argument_checks.h"
#include "constraints/dimension_dispatch.h"
#include "vigil/constraints.h"

namespace vigil {
namespace {

// D = p: the position itself.
template <int kDim>
struct Position {
  template <typename T>
  void operator()(const T* x, T* d) const {
    for (int i = 0; i < kDim; ++i) d[i] = x[i];
  }
};

}  // namespace

BoundsConstraint::BoundsConstraint(std::string name, Eigen::VectorXd min,
                                   Eigen::VectorXd max, int num_agents,
                                   int horizon)
    : BuiltinConstraint(
          std::move(name),
          internal::CheckedDimension(static_cast<int>(min.size()), "bounds"),
          BoundsSpec{min, max}) {
  for (int a = 0; a < num_agents; ++a) {
    for (int j = 0; j <= horizon; ++j) {
      const std::array<PositionRef, 1> stencil = {PositionRef{a, j}};
      AddTerm(stencil, dimension());
    }
  }
}

void BoundsConstraint::EvaluateTerm(int /*t*/, const double* x, double* d,
                                    double* jacobian) const {
  internal::EvaluateForDimension<Position, 1, 1>(dimension(), x, d, jacobian);
}

void BoundsConstraint::ProjectTerm(int /*t*/, const double* v,
                                   double* z) const {
  for (int i = 0; i < dimension(); ++i)
    z[i] = std::clamp(v[i], min()[i], max()[i]);
}

}  // namespace vigil

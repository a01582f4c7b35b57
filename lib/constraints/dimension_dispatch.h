// Runs autodiff for dimension 2 or 3, chosen at run time.
#ifndef VIGIL_CONSTRAINTS_DIMENSION_DISPATCH_H_
#define VIGIL_CONSTRAINTS_DIMENSION_DISPATCH_H_

#include <type_traits>

#include "vigil/autodiff_constraint.h"

namespace vigil::internal {

// Calls AutoDiffEvaluate on make_functor(std::integral_constant<int, kDim>)
// with kStencil positions as inputs and rows(kDim) outputs.  kRowsPerDim
// rows per coordinate when kRowsPerDim > 0, else exactly one row.
template <int kStencil, int kRowsPerDim, class MakeFunctor>
void EvaluateForDimension(int dimension, const MakeFunctor& make_functor,
                          const double* x, double* d, double* jacobian) {
  constexpr int kRows2 = kRowsPerDim > 0 ? 2 * kRowsPerDim : 1;
  constexpr int kRows3 = kRowsPerDim > 0 ? 3 * kRowsPerDim : 1;
  if (dimension == 2) {
    AutoDiffEvaluate<2 * kStencil, kRows2>(
        make_functor(std::integral_constant<int, 2>{}), x, d, jacobian);
  } else {
    AutoDiffEvaluate<3 * kStencil, kRows3>(
        make_functor(std::integral_constant<int, 3>{}), x, d, jacobian);
  }
}

}  // namespace vigil::internal

#endif  // VIGIL_CONSTRAINTS_DIMENSION_DISPATCH_H_

// Runs autodiff for dimension 2 or 3, chosen at run time.
#ifndef VIGIL_CONSTRAINTS_DIMENSION_DISPATCH_H_
#define VIGIL_CONSTRAINTS_DIMENSION_DISPATCH_H_

#include "vigil/autodiff_constraint.h"

namespace vigil::internal {

// Evaluates Functor<kDim>{args...} (a functor for AutoDiffEvaluate) with
// kDim = dimension (2 or 3).  A term reads kStencil positions and writes
// kRowsPerDim * kDim values, or one value when kRowsPerDim is 0.
template <template <int> class Functor, int kStencil, int kRowsPerDim,
          class... Args>
void EvaluateForDimension(int dimension, const double* x, double* d,
                          double* jacobian, const Args&... args) {
  constexpr int kRows2 = kRowsPerDim > 0 ? 2 * kRowsPerDim : 1;
  constexpr int kRows3 = kRowsPerDim > 0 ? 3 * kRowsPerDim : 1;
  if (dimension == 2) {
    AutoDiffEvaluate<2 * kStencil, kRows2>(Functor<2>{args...}, x, d, jacobian);
  } else {
    AutoDiffEvaluate<3 * kStencil, kRows3>(Functor<3>{args...}, x, d, jacobian);
  }
}

}  // namespace vigil::internal

#endif  // VIGIL_CONSTRAINTS_DIMENSION_DISPATCH_H_

// Helpers for code templated on double or ceres::Jet.
#ifndef VIGIL_CONSTRAINTS_JET_SCALAR_H_
#define VIGIL_CONSTRAINTS_JET_SCALAR_H_

#include <ceres/jet.h>

#include <cmath>

namespace vigil::internal {

// The value part of a scalar (the number itself, or a Jet's .a).
inline double ScalarValue(double x) { return x; }
template <typename T, int N>
double ScalarValue(const ceres::Jet<T, N>& x) {
  return x.a;
}

// Euclidean norm of v[0..kDim) whose derivative stays finite at 0: there the
// norm has no gradient, and we return v[0] (value 0, derivative e_0, one of
// its subgradients) instead of sqrt(0), whose Jet derivative is NaN.
template <int kDim, typename T>
T GuardedNorm(const T* v) {
  T r2 = v[0] * v[0];
  for (int i = 1; i < kDim; ++i) r2 += v[i] * v[i];
  if (ScalarValue(r2) <= 0.0) return v[0];
  using std::sqrt;
  return sqrt(r2);
}

}  // namespace vigil::internal

#endif  // VIGIL_CONSTRAINTS_JET_SCALAR_H_

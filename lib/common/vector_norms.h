// Dot products and Euclidean norms of dense vectors, summed in index order
// (so that a result does not depend on which caller computes it).
#ifndef VIGIL_COMMON_VECTOR_NORMS_H_
#define VIGIL_COMMON_VECTOR_NORMS_H_

#include <cmath>
#include <cstddef>
#include <span>

namespace vigil::internal {

// sum_i a_i b_i over the first a.size() entries (b at least as long).
inline double Dot(std::span<const double> a, std::span<const double> b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i] * b[i];
  return sum;
}

inline double SquaredNorm(std::span<const double> a) { return Dot(a, a); }

inline double Norm(std::span<const double> a) {
  return std::sqrt(SquaredNorm(a));
}

}  // namespace vigil::internal

#endif  // VIGIL_COMMON_VECTOR_NORMS_H_

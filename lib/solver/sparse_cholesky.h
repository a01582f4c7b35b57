// A thin owner of CHOLMOD's supernodal Cholesky factorisation for a matrix
// whose pattern is fixed: analyse once, factorise many times.
#ifndef VIGIL_SOLVER_SPARSE_CHOLESKY_H_
#define VIGIL_SOLVER_SPARSE_CHOLESKY_H_

#include <memory>
#include <string>

namespace vigil::internal {

enum class FactorizationResult { kSuccess, kNotPositiveDefinite, kFailure };

// Symmetric positive definite A given by its upper triangle in compressed
// columns (sorted row indices).  No allocation after Analyze(): the matrix,
// factor and solve workspaces are reused.
class SparseCholesky {
 public:
  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  // Symbolic analysis (fill-reducing ordering, supernodes) of the pattern.
  bool Analyze(int n, const int* col_ptr, const int* row_index);
  // Numeric factorisation with the analysed pattern's values.
  FactorizationResult Factorize(const double* values);
  // x = A^{-1} b with the last successful factorisation.  x may alias b.
  bool Solve(const double* b, double* x);

  int size() const;
  const std::string& last_error() const { return last_error_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string last_error_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_SPARSE_CHOLESKY_H_

// A thin owner of CHOLMOD's supernodal Cholesky factorisation for a matrix
// whose pattern is fixed: analyse once, factorise many times.
#ifndef VIGIL_SOLVER_SPARSE_CHOLESKY_H_
#define VIGIL_SOLVER_SPARSE_CHOLESKY_H_

#include <memory>
#include <string>
#include <vector>

namespace vigil::internal {

enum class FactorizationResult { kSuccess, kNotPositiveDefinite, kFailure };

// Fill-reducing orderings.  kDefault is CHOLMOD's own strategy: AMD, and
// METIS too when AMD's fill is high (flop / nnz(L) >= 500 and nnz(L) /
// nnz(A) >= 5), keeping the one with the smaller nnz(L).  kBest tries AMD,
// METIS, NESDIS and the given permutation (when there is one) and keeps the one
// with the fewest flops.  COLAMD orders A A^T and is AMD on a symmetric matrix.
enum class Ordering {
  kDefault,
  kAmd,
  kMetis,
  kNesdis,
  kNatural,
  kGiven,
  kBest
};

// What the symbolic analysis predicts for one numeric factorisation.
struct FactorFigures {
  double flops = 0.0;            // of a simplicial LL^T (CHOLMOD's fl)
  double factor_nonzeros = 0.0;  // nnz(L) (CHOLMOD's lnz)
  std::string ordering;          // the ordering CHOLMOD selected
};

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
  // `permutation` (n entries, new -> old) is used by kGiven and tried by
  // kBest.
  bool Analyze(int n, const int* col_ptr, const int* row_index,
               Ordering ordering = Ordering::kDefault,
               const std::vector<int>& permutation = {});
  // Numeric factorisation with the analysed pattern's values.
  FactorizationResult Factorize(const double* values);
  // x = A^{-1} b with the last successful factorisation.  x may alias b.
  bool Solve(const double* b, double* x);

  int size() const;
  const std::string& last_error() const { return last_error_; }
  // Of the last successful Analyze().
  const FactorFigures& figures() const { return figures_; }
  // Seconds the next Factorize() should take: the analysis' flops at the
  // fastest rate measured so far, or at kAssumedFlopsPerSecond before any
  // factorisation was timed.  Optimistic by construction, so that a caller
  // refusing work on it refuses only what cannot fit.
  double PredictedFactorSeconds() const;
  static constexpr double kAssumedFlopsPerSecond = 2e10;
  // Seconds an Analyze() of a pattern with `nonzeros` entries should take:
  // at the fastest rate (entries per second) measured so far, or at
  // kAssumedNonzerosPerSecond before any; optimistic, as above.
  double PredictedAnalysisSeconds(double nonzeros) const;
  static constexpr double kAssumedNonzerosPerSecond = 1e8;

 private:
  struct Impl;
  bool AnalyzeUntimed(int n, const int* col_ptr, const int* row_index,
                      Ordering ordering, const std::vector<int>& permutation);
  bool AnalyzeWithMethods(const std::vector<int>* permutation);
  bool KeepFewestFlops(const std::vector<int>& permutation);
  bool AnalyzePermuted();
  bool BuildPermuted(bool lower);

  std::unique_ptr<Impl> impl_;
  std::string last_error_;
  FactorFigures figures_;
  double flops_per_second_ = 0.0;     // the fastest measured, 0 before any
  double nonzeros_per_second_ = 0.0;  // of Analyze(), likewise
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_SPARSE_CHOLESKY_H_

#include "solver/sparse_cholesky.h"

#include <cholmod.h>

#include <algorithm>
#include <chrono>
#include <iterator>
#include <tuple>
#include <utility>

namespace vigil::internal {

struct SparseCholesky::Impl {
  cholmod_common common;
  // The caller's matrix (upper triangle), for the ordering's analysis.
  cholmod_sparse* matrix = nullptr;
  // P A P^T in the triangle CHOLMOD factorises in place (lower for a
  // supernodal factor, upper for a simplicial one), refilled from the
  // caller's values through `source`; its factor has the natural ordering.
  cholmod_sparse* permuted = nullptr;
  std::vector<int> source;       // permuted->x[t] = values[source[t]]
  std::vector<int> permutation;  // new -> old, the ordering's
  cholmod_factor* factor = nullptr;
  cholmod_dense* rhs = nullptr;
  cholmod_dense* solution = nullptr;
  cholmod_dense* work_y = nullptr;
  cholmod_dense* work_e = nullptr;
  bool factorized = false;
  // cholmod_start's methods, restored before each analysis.
  decltype(cholmod_common::method) default_methods;

  Impl() {
    cholmod_start(&common);
    // CHOLMOD_AUTO: supernodal when the factor is dense enough for BLAS to
    // pay (CHOLMOD's flop/nnz switch); the small banded normal matrices of
    // short horizons factor ~30x faster simplicially (measured).
    common.supernodal = CHOLMOD_AUTO;
    common.final_ll = 1;
    common.quick_return_if_not_posdef = 1;
    common.print = 0;  // NOT_POSDEF is expected and handled by the caller
    common.error_handler = nullptr;
    std::copy(std::begin(common.method), std::end(common.method),
              std::begin(default_methods));
  }
  void Release() {
    if (matrix) cholmod_free_sparse(&matrix, &common);
    if (permuted) cholmod_free_sparse(&permuted, &common);
    source.clear();
    permutation.clear();
    if (factor) cholmod_free_factor(&factor, &common);
    if (rhs) cholmod_free_dense(&rhs, &common);
    if (solution) cholmod_free_dense(&solution, &common);
    if (work_y) cholmod_free_dense(&work_y, &common);
    if (work_e) cholmod_free_dense(&work_e, &common);
    factorized = false;
  }
  ~Impl() {
    Release();
    cholmod_finish(&common);
  }
};

namespace {

const char* OrderingName(int ordering) {
  switch (ordering) {
    case CHOLMOD_NATURAL:
      return "natural";
    case CHOLMOD_GIVEN:
      return "given";
    case CHOLMOD_AMD:
      return "AMD";
    case CHOLMOD_METIS:
      return "METIS";
    case CHOLMOD_NESDIS:
      return "NESDIS";
    case CHOLMOD_COLAMD:
      return "COLAMD";
    case CHOLMOD_POSTORDERED:
      return "postordered";
    default:
      return "unknown";
  }
}

// Sets the methods CHOLMOD tries; returns whether it needs the permutation.
bool SetMethods(Ordering ordering, bool have_permutation,
                cholmod_common* common) {
  auto only = [common](int method) {
    common->nmethods = 1;
    common->method[0].ordering = method;
  };
  switch (ordering) {
    case Ordering::kDefault:
      common->nmethods = 0;
      return false;
    case Ordering::kAmd:
      only(CHOLMOD_AMD);
      return false;
    case Ordering::kMetis:
      only(CHOLMOD_METIS);
      return false;
    case Ordering::kNesdis:
      only(CHOLMOD_NESDIS);
      return false;
    case Ordering::kNatural:
      only(CHOLMOD_NATURAL);
      return false;
    case Ordering::kGiven:
      only(CHOLMOD_GIVEN);
      return true;
    case Ordering::kBest: {
      int k = 0;
      if (have_permutation) common->method[k++].ordering = CHOLMOD_GIVEN;
      for (const int method : {CHOLMOD_AMD, CHOLMOD_METIS, CHOLMOD_NESDIS}) {
        common->method[k++].ordering = method;
      }
      common->nmethods = k;
      return have_permutation;
    }
  }
  return false;
}

}  // namespace

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;

int SparseCholesky::size() const {
  return impl_->permuted ? static_cast<int>(impl_->permuted->nrow) : 0;
}

bool SparseCholesky::Analyze(int n, const int* col_ptr, const int* row_index,
                             Ordering ordering,
                             const std::vector<int>& permutation) {
  const auto start = std::chrono::steady_clock::now();
  if (!AnalyzeUntimed(n, col_ptr, row_index, ordering, permutation)) {
    return false;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  if (seconds > 0.0) {
    nonzeros_per_second_ = std::max(nonzeros_per_second_, col_ptr[n] / seconds);
  }
  return true;
}

double SparseCholesky::PredictedAnalysisSeconds(double nonzeros) const {
  const double rate = nonzeros_per_second_ > 0.0 ? nonzeros_per_second_
                                                 : kAssumedNonzerosPerSecond;
  return nonzeros / rate;
}

bool SparseCholesky::AnalyzeUntimed(int n, const int* col_ptr,
                                    const int* row_index, Ordering ordering,
                                    const std::vector<int>& permutation) {
  Impl& m = *impl_;
  m.Release();
  figures_ = FactorFigures();
  std::copy(std::begin(m.default_methods), std::end(m.default_methods),
            std::begin(m.common.method));
  const bool given = SetMethods(ordering, !permutation.empty(), &m.common);
  if (given && static_cast<int>(permutation.size()) != n) {
    last_error_ = "Analyze: the permutation has " +
                  std::to_string(permutation.size()) + " entries, not " +
                  std::to_string(n);
    return false;
  }
  const size_t nnz = col_ptr[n];
  m.matrix = cholmod_allocate_sparse(n, n, nnz, /*sorted=*/1, /*packed=*/1,
                                     /*stype=*/1, CHOLMOD_REAL, &m.common);
  m.rhs = cholmod_zeros(n, 1, CHOLMOD_REAL, &m.common);
  if (!m.matrix || !m.rhs) {
    last_error_ = "cholmod: out of memory allocating the matrix";
    return false;
  }
  std::copy_n(col_ptr, n + 1, static_cast<int*>(m.matrix->p));
  std::copy_n(row_index, nnz, static_cast<int*>(m.matrix->i));
  std::fill_n(static_cast<double*>(m.matrix->x), nnz, 0.0);
  if (!AnalyzeWithMethods(given ? &permutation : nullptr)) return false;
  if (ordering == Ordering::kBest && !KeepFewestFlops(permutation)) {
    return false;
  }
  figures_.flops = m.common.fl;
  figures_.factor_nonzeros = m.common.lnz;
  figures_.ordering = OrderingName(m.factor->ordering);
  return AnalyzePermuted();
}

// CHOLMOD's factorisation of a permuted matrix first builds P A P^T (in a
// newly allocated matrix, every call); of a matrix in the natural ordering
// in the triangle it factorises (lower when supernodal, upper when
// simplicial) it reads the input directly.  So the chosen ordering's
// matrix is built once here, with a map from the caller's values, and
// analysed again in the natural ordering without postordering: the same
// elimination tree, supernodes and arithmetic, without the copy.
bool SparseCholesky::AnalyzePermuted() {
  Impl& m = *impl_;
  const int n = static_cast<int>(m.matrix->nrow);
  const int* perm = static_cast<const int*>(m.factor->Perm);
  m.permutation.assign(perm, perm + n);
  const bool lower = m.factor->is_super;
  if (!BuildPermuted(lower)) return false;
  const auto saved = std::make_pair(m.common.supernodal, m.common.postorder);
  m.common.supernodal = lower ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
  m.common.postorder = 0;
  m.common.nmethods = 1;
  m.common.method[0].ordering = CHOLMOD_NATURAL;
  cholmod_free_factor(&m.factor, &m.common);
  m.factor = cholmod_analyze(m.permuted, &m.common);
  std::tie(m.common.supernodal, m.common.postorder) = saved;
  if (!m.factor || m.common.status < CHOLMOD_OK ||
      m.factor->ordering != CHOLMOD_NATURAL) {
    last_error_ = "cholmod_analyze of the permuted matrix failed, status " +
                  std::to_string(m.common.status);
    return false;
  }
  cholmod_free_sparse(&m.matrix, &m.common);
  return true;
}

// m.permuted = P A P^T, A the caller's upper triangle in m.matrix, in the
// lower (or upper) triangle with sorted columns, and m.source.
bool SparseCholesky::BuildPermuted(bool lower) {
  Impl& m = *impl_;
  const int n = static_cast<int>(m.matrix->nrow);
  const int* col_ptr = static_cast<const int*>(m.matrix->p);
  const int* row_index = static_cast<const int*>(m.matrix->i);
  const int nnz = col_ptr[n];
  std::vector<int> inverse(n);
  for (int k = 0; k < n; ++k) inverse[m.permutation[k]] = k;
  // Entry t of A lands at (row[t], col[t]) of P A P^T's kept triangle.
  std::vector<int> row(nnz), col(nnz);
  for (int j = 0; j < n; ++j) {
    for (int t = col_ptr[j]; t < col_ptr[j + 1]; ++t) {
      const int a = inverse[row_index[t]], b = inverse[j];
      row[t] = lower ? std::max(a, b) : std::min(a, b);
      col[t] = lower ? std::min(a, b) : std::max(a, b);
    }
  }
  m.permuted = cholmod_allocate_sparse(n, n, nnz, /*sorted=*/1, /*packed=*/1,
                                       lower ? -1 : 1, CHOLMOD_REAL, &m.common);
  if (!m.permuted) {
    last_error_ = "cholmod: out of memory allocating the permuted matrix";
    return false;
  }
  int* p = static_cast<int*>(m.permuted->p);
  int* i = static_cast<int*>(m.permuted->i);
  std::fill_n(p, n + 1, 0);
  for (int t = 0; t < nnz; ++t) ++p[col[t] + 1];
  for (int j = 0; j < n; ++j) p[j + 1] += p[j];
  m.source.resize(nnz);
  std::vector<int> next(p, p + n);
  for (int t = 0; t < nnz; ++t) m.source[next[col[t]]++] = t;
  for (int j = 0; j < n; ++j) {
    std::sort(m.source.begin() + p[j], m.source.begin() + p[j + 1],
              [&row](int s, int t) { return row[s] < row[t]; });
    for (int k = p[j]; k < p[j + 1]; ++k) i[k] = row[m.source[k]];
  }
  std::fill_n(static_cast<double*>(m.permuted->x), nnz, 0.0);
  return true;
}

// cholmod_analyze(_p) with the methods set in common; the factor replaces
// any earlier one.  CHOLMOD's int interface takes a non-const permutation
// it does not modify.
bool SparseCholesky::AnalyzeWithMethods(const std::vector<int>* permutation) {
  Impl& m = *impl_;
  if (m.factor) cholmod_free_factor(&m.factor, &m.common);
  m.factor =
      permutation != nullptr
          ? cholmod_analyze_p(m.matrix, const_cast<int*>(permutation->data()),
                              nullptr, 0, &m.common)
          : cholmod_analyze(m.matrix, &m.common);
  if (!m.factor || m.common.status < CHOLMOD_OK) {
    last_error_ =
        "cholmod_analyze failed, status " + std::to_string(m.common.status);
    return false;
  }
  return true;
}

// CHOLMOD keeps the method with the smallest nnz(L); the factorisation's
// cost is its flop count, so when another tried method needs fewer flops
// the analysis is redone with that one alone.
bool SparseCholesky::KeepFewestFlops(const std::vector<int>& permutation) {
  Impl& m = *impl_;
  int best = m.common.selected;
  for (int i = 0; i < m.common.nmethods; ++i) {
    if (m.common.method[i].fl > 0.0 &&
        m.common.method[i].fl < m.common.method[best].fl) {
      best = i;
    }
  }
  if (best == m.common.selected) return true;
  const int method = m.common.method[best].ordering;
  m.common.nmethods = 1;
  m.common.method[0].ordering = method;
  return AnalyzeWithMethods(method == CHOLMOD_GIVEN ? &permutation : nullptr);
}

double SparseCholesky::PredictedFactorSeconds() const {
  const double rate =
      flops_per_second_ > 0.0 ? flops_per_second_ : kAssumedFlopsPerSecond;
  return figures_.flops / rate;
}

FactorizationResult SparseCholesky::Factorize(const double* values) {
  Impl& m = *impl_;
  m.factorized = false;
  if (!m.factor) {
    last_error_ = "Factorize before a successful Analyze";
    return FactorizationResult::kFailure;
  }
  double* x = static_cast<double*>(m.permuted->x);
  for (size_t t = 0; t < m.source.size(); ++t) x[t] = values[m.source[t]];
  const auto start = std::chrono::steady_clock::now();
  const int ok = cholmod_factorize(m.permuted, m.factor, &m.common);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  if (m.common.status == CHOLMOD_NOT_POSDEF) {
    return FactorizationResult::kNotPositiveDefinite;
  }
  if (!ok || m.common.status < CHOLMOD_OK) {
    last_error_ =
        "cholmod_factorize failed, status " + std::to_string(m.common.status);
    return FactorizationResult::kFailure;
  }
  m.factorized = true;
  if (seconds > 0.0) {
    flops_per_second_ = std::max(flops_per_second_, figures_.flops / seconds);
  }
  return FactorizationResult::kSuccess;
}

bool SparseCholesky::Solve(const double* b, double* x) {
  Impl& m = *impl_;
  if (!m.factorized) {
    last_error_ = "Solve without a successful factorisation";
    return false;
  }
  const size_t n = m.permuted->nrow;
  double* rhs = static_cast<double*>(m.rhs->x);
  for (size_t k = 0; k < n; ++k) rhs[k] = b[m.permutation[k]];
  if (!cholmod_solve2(CHOLMOD_A, m.factor, m.rhs, nullptr, &m.solution, nullptr,
                      &m.work_y, &m.work_e, &m.common)) {
    last_error_ =
        "cholmod_solve2 failed, status " + std::to_string(m.common.status);
    return false;
  }
  const double* y = static_cast<const double*>(m.solution->x);
  for (size_t k = 0; k < n; ++k) x[m.permutation[k]] = y[k];
  return true;
}

}  // namespace vigil::internal

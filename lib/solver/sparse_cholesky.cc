#include "solver/sparse_cholesky.h"

#include <cholmod.h>

#include <algorithm>

namespace vigil::internal {

struct SparseCholesky::Impl {
  cholmod_common common;
  cholmod_sparse* matrix = nullptr;
  cholmod_factor* factor = nullptr;
  cholmod_dense* rhs = nullptr;
  cholmod_dense* solution = nullptr;
  cholmod_dense* work_y = nullptr;
  cholmod_dense* work_e = nullptr;
  bool factorized = false;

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
  }
  void Release() {
    if (matrix) cholmod_free_sparse(&matrix, &common);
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

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;

int SparseCholesky::size() const {
  return impl_->matrix ? static_cast<int>(impl_->matrix->nrow) : 0;
}

bool SparseCholesky::Analyze(int n, const int* col_ptr, const int* row_index) {
  Impl& m = *impl_;
  m.Release();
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
  m.factor = cholmod_analyze(m.matrix, &m.common);
  if (!m.factor || m.common.status < CHOLMOD_OK) {
    last_error_ =
        "cholmod_analyze failed, status " + std::to_string(m.common.status);
    return false;
  }
  return true;
}

FactorizationResult SparseCholesky::Factorize(const double* values) {
  Impl& m = *impl_;
  m.factorized = false;
  if (!m.factor) {
    last_error_ = "Factorize before a successful Analyze";
    return FactorizationResult::kFailure;
  }
  const size_t nnz = static_cast<const int*>(m.matrix->p)[m.matrix->ncol];
  std::copy_n(values, nnz, static_cast<double*>(m.matrix->x));
  const int ok = cholmod_factorize(m.matrix, m.factor, &m.common);
  if (m.common.status == CHOLMOD_NOT_POSDEF) {
    return FactorizationResult::kNotPositiveDefinite;
  }
  if (!ok || m.common.status < CHOLMOD_OK) {
    last_error_ =
        "cholmod_factorize failed, status " + std::to_string(m.common.status);
    return FactorizationResult::kFailure;
  }
  m.factorized = true;
  return FactorizationResult::kSuccess;
}

bool SparseCholesky::Solve(const double* b, double* x) {
  Impl& m = *impl_;
  if (!m.factorized) {
    last_error_ = "Solve without a successful factorisation";
    return false;
  }
  const size_t n = m.matrix->nrow;
  std::copy_n(b, n, static_cast<double*>(m.rhs->x));
  if (!cholmod_solve2(CHOLMOD_A, m.factor, m.rhs, nullptr, &m.solution, nullptr,
                      &m.work_y, &m.work_e, &m.common)) {
    last_error_ =
        "cholmod_solve2 failed, status " + std::to_string(m.common.status);
    return false;
  }
  std::copy_n(static_cast<const double*>(m.solution->x), n, x);
  return true;
}

}  // namespace vigil::internal

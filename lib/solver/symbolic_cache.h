// The symbolic analysis of the normal matrix, kept across the solves of one
// vigil::Solver: a solve whose pattern is the one analysed skips the
// analysis (the ordering and elimination tree depend on the pattern only).
#ifndef VIGIL_SOLVER_SYMBOLIC_CACHE_H_
#define VIGIL_SOLVER_SYMBOLIC_CACHE_H_

#include <vector>

#include "solver/normal_matrix.h"
#include "solver/sparse_cholesky.h"

namespace vigil::internal {

struct SymbolicCache {
  SparseCholesky cholesky;
  bool analysed = false;
  std::vector<int> col_ptr, row_index;  // the pattern `cholesky` analysed

  bool Matches(const NormalMatrix& normal) const {
    return analysed && normal.col_ptr() == col_ptr &&
           normal.row_index() == row_index;
  }
  // Analyses `normal`'s pattern unless it is the one analysed; true when
  // it analysed.
  bool Analyze(const NormalMatrix& normal) {
    if (Matches(normal)) return false;
    if (normal.size() > 0) {
      cholesky.Analyze(normal.size(), normal.col_ptr().data(),
                       normal.row_index().data());
    }
    col_ptr = normal.col_ptr();
    row_index = normal.row_index();
    analysed = true;
    return true;
  }
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_SYMBOLIC_CACHE_H_

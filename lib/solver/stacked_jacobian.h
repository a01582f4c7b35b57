// D(q) of several stencil functions stacked into one vector, and its sparse
// Jacobian over the free variables (fixed positions are constants).
#ifndef VIGIL_SOLVER_STACKED_JACOBIAN_H_
#define VIGIL_SOLVER_STACKED_JACOBIAN_H_

#include <span>
#include <vector>

#include "solver/variable_layout.h"
#include "vigil/constraint.h"
#include "vigil/trajectory.h"

namespace vigil::internal {

// One evaluation: D at every row and the Jacobian's non-zero values.
struct StackedValues {
  std::vector<double> d;
  std::vector<double> jacobian;
};

// The rows of function f follow those of f - 1; within a function, rows
// follow its terms.  The Jacobian is CSR; each term owns a dense row-major
// block (term rows x term columns) of the value array, its columns being
// the term's distinct free columns in increasing order.  The pattern and
// every term's offsets are computed once, in the constructor.
class StackedJacobian {
 public:
  struct Term {
    int function = 0;
    int term = 0;       // index within its function
    int row_begin = 0;  // global row of its first value
    int rows = 0;
    int column_begin = 0;  // into term_columns
    int num_columns = 0;   // distinct free columns
    int block_begin = 0;   // into the Jacobian values
    int map_begin = 0;     // into the stencil-coordinate -> column map
    int stencil_size = 0;
  };

  StackedJacobian(std::vector<const StencilFunction*> functions,
                  const VariableLayout& layout, int num_threads);

  int num_functions() const { return static_cast<int>(functions_.size()); }
  const StencilFunction& function(int f) const { return *functions_[f]; }
  int num_rows() const { return function_rows_.back(); }
  int num_columns() const { return num_columns_; }
  int num_nonzeros() const { return num_nonzeros_; }
  int num_terms() const { return static_cast<int>(terms_.size()); }
  // Total of the terms' num_columns (term_columns spans index into it).
  int num_term_columns() const {
    return static_cast<int>(term_columns_.size());
  }
  int function_row_begin(int f) const { return function_rows_[f]; }
  int function_row_end(int f) const { return function_rows_[f + 1]; }
  int function_term_begin(int f) const { return function_terms_[f]; }
  int function_term_end(int f) const { return function_terms_[f + 1]; }
  const Term& term(int g) const { return terms_[g]; }
  std::span<const int> term_columns(int g) const {
    return {term_columns_.data() + terms_[g].column_begin,
            static_cast<size_t>(terms_[g].num_columns)};
  }

  // CSR pattern (row_ptr has num_rows + 1 entries).
  const std::vector<int>& row_ptr() const { return row_ptr_; }
  const std::vector<int>& column_index() const { return column_index_; }

  // Evaluates D (and the Jacobian when `jacobian`) at q, resizing `out` on
  // first use only.  Terms are evaluated in parallel; each writes only its
  // own rows and block, so results do not depend on the thread count.
  void Evaluate(const Trajectory& q, bool jacobian, StackedValues* out) const;

  // out += scale * J_f^T w, w holding f's rows (w[0] is f's first row).
  void TransposeMultiplyAdd(const StackedValues& values, int f, double scale,
                            const double* w, double* out) const;

 private:
  std::vector<const StencilFunction*> functions_;
  int dimension_;
  int num_columns_;
  int num_nonzeros_ = 0;
  int num_threads_;
  std::vector<int> function_rows_{0};
  std::vector<int> function_terms_{0};
  std::vector<Term> terms_;
  std::vector<int> term_columns_;
  std::vector<int> coordinate_map_;  // stencil coordinate -> local column
  std::vector<int> row_ptr_, column_index_;
  // Per-thread scratch: packed stencil positions and the dense Jacobian.
  mutable std::vector<std::vector<double>> scratch_x_, scratch_jacobian_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_STACKED_JACOBIAN_H_

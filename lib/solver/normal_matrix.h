// The Gauss-Newton normal matrix H = sum_t w_t J_t^T J_t + curvature blocks,
// stored as the upper triangle in compressed columns (CHOLMOD's stype = 1).
#ifndef VIGIL_SOLVER_NORMAL_MATRIX_H_
#define VIGIL_SOLVER_NORMAL_MATRIX_H_

#include <span>
#include <vector>

#include "solver/stacked_jacobian.h"
#include "solver/variable_layout.h"

namespace vigil::internal {

// The pattern is the union of every term's column clique and a dense
// dimension x dimension block per free position (for objective curvature);
// it and the offset of every contribution into the value array are
// computed once, in the constructor.  Assembly adds terms in a fixed order.
class NormalMatrix {
 public:
  NormalMatrix(const StackedJacobian& jacobian, const VariableLayout& layout);

  int size() const { return static_cast<int>(col_ptr_.size()) - 1; }
  int num_nonzeros() const { return static_cast<int>(row_index_.size()); }
  const std::vector<int>& col_ptr() const { return col_ptr_; }
  const std::vector<int>& row_index() const { return row_index_; }
  // Values with the damping of the last SetDamping call.
  const std::vector<double>& values() const { return values_; }
  const std::vector<double>& base_values() const { return base_; }

  // base = sum_t term_weights[t] J_t^T J_t + the blocks in `curvature`
  // (trajectory layout, ObjectiveTerm::AddCurvature's convention; may be
  // null).  Terms with weight 0 are skipped.  Resets the damping to 0.
  void Assemble(const StackedJacobian& jacobian, const StackedValues& values,
                std::span<const double> term_weights, const double* curvature,
                const VariableLayout& layout);
  // As above, but a term g with rank_one[g] != 0 adds w_g r_g r_g^T, with
  // r_g the row of its num_columns values at rows[term.column_begin]
  // (the Gauss-Newton matrix of a distance along one normal), plus
  // full_weights[g] J_g^T J_g when full_weights is given (the tangential
  // curvature of the distance to a ball).
  void Assemble(const StackedJacobian& jacobian, const StackedValues& values,
                std::span<const double> term_weights,
                std::span<const unsigned char> rank_one, const double* rows,
                const double* curvature, const VariableLayout& layout,
                std::span<const double> full_weights = {});

  // base += value * I (a proximal term); values follow.
  void AddToDiagonal(double value);

  // values = base + diag(scaled * max(base_ii, scale_i, floor) + absolute),
  // scale_i = scale[i] when `scale` is not null (else 0).
  void SetDamping(double scaled, double floor, double absolute,
                  const double* scale = nullptr);

  // y = base * x (the undamped symmetric matrix).
  void MultiplyBase(const double* x, double* y) const;

 private:
  int Find(int row, int col) const;

  std::vector<int> col_ptr_, row_index_;
  std::vector<double> base_, values_;
  std::vector<int> diagonal_;
  std::vector<int> term_pair_begin_;    // per term, into pair_offsets_
  std::vector<int> pair_offsets_;       // upper pairs i <= j of local columns
  std::vector<int> curvature_offsets_;  // per free position, upper pairs
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_NORMAL_MATRIX_H_

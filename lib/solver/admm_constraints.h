// How each constraint enters ADMM.
//
// A separable constraint (a product of per-term sets: travel, zones,
// bounds, separation) enters with its own rows: w_c = D_c(q), Z as given.
//
// Any other constraint (a union such as "some step of the window", i.e.
// meetings and waypoints) enters through one scalar row, the distance of
// D_c to its set, w_c = phi_c(q) = |D_c - P_c(D_c)|, with Z~ = (-inf, 0].
// Splitting the vector D_c instead resets the dual whenever the projection
// switches to another term (the accumulated u of the released term is
// dropped and then pushes the wrong way), which 2-cycles; the scalar keeps
// one dual that accumulates whichever term is closest, as the authors'
// scalar min-distance formulation did.  Its Jacobian n^T J_c, with
// n = (D_c - P_c(D_c)) / phi_c, is stored in place of each term's block
// (row 0 of the block holds n_g^T J_g, the other rows zero), so the normal
// matrix keeps its pattern; products across terms (when one projection
// moves several terms) are dropped from J~^T J~ (block-diagonal
// Gauss-Newton).  The distance of a union is taken to its admissible
// members only (the presolve's Reachability), so phi_c is the distance to
// the nearest member that the travel bounds can reach.
#ifndef VIGIL_SOLVER_ADMM_CONSTRAINTS_H_
#define VIGIL_SOLVER_ADMM_CONSTRAINTS_H_

#include <vector>

#include "solver/reachability.h"
#include "solver/stacked_jacobian.h"
#include "vigil/problem.h"

namespace vigil::internal {

// The row layout, shared with callers that build SolverStates: a constraint
// that is not separable (a union: meetings, waypoints) enters as one scalar
// row; a separable one with its num_rows() rows.
bool EntersAsScalarRow(const Constraint& constraint);
int AdmmRows(const Constraint& constraint);

class AdmmConstraints {
 public:
  // Functions [0, problem.num_constraints()) of `jacobian` are the
  // problem's constraints, in order.  `reachability` restricts the unions'
  // projections; it must outlive this object.
  AdmmConstraints(const Problem& problem, const StackedJacobian& jacobian,
                  const Reachability& reachability);

  int num_constraints() const { return static_cast<int>(scalar_.size()); }
  int num_rows() const { return row_begin_.back(); }
  int row_begin(int c) const { return row_begin_[c]; }
  int row_end(int c) const { return row_begin_[c + 1]; }
  bool scalar(int c) const { return scalar_[c] != 0; }

  // w <- the ADMM values at the evaluation `values`; when `jacobian`, the
  // blocks of scalar constraints are replaced by n_g^T J_g (see above).
  void Transform(StackedValues* values, bool jacobian,
                 std::vector<double>* w) const;
  // z <- P~_c(v) for every constraint (v, z: ADMM rows; may alias).
  void Project(const double* v, double* z) const;
  // out += scale * J~_c^T w, w indexed by ADMM row; `values` transformed.
  void TransposeMultiplyAdd(const StackedValues& values, int c, double scale,
                            const double* w, double* out) const;
  // f(column) for every free column that constraint c's rows touch (the
  // entries TransposeMultiplyAdd can change; a column may repeat), so that
  // per-constraint work costs c's size, not the number of variables.
  template <class F>
  void ForEachColumn(int c, F&& f) const {
    for (int g = jacobian_.function_term_begin(c);
         g < jacobian_.function_term_end(c); ++g) {
      for (const int column : jacobian_.term_columns(g)) f(column);
    }
  }

 private:
  const Problem& problem_;
  const StackedJacobian& jacobian_;
  const Reachability& reachability_;
  std::vector<unsigned char> scalar_;
  std::vector<int> row_begin_{0};
  mutable std::vector<double> projection_, normal_, scratch_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_ADMM_CONSTRAINTS_H_

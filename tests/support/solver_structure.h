// The structure Solve() builds (stacked Jacobian, ADMM rows; the solver's
// own builder), evaluated at a perturbed trajectory, for the tests that
// check one internal rule at a time.
#ifndef VIGIL_TESTS_SUPPORT_SOLVER_STRUCTURE_H_
#define VIGIL_TESTS_SUPPORT_SOLVER_STRUCTURE_H_

#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "solver/normal_matrix.h"
#include "solver/phase_timer.h"
#include "solver/q_step.h"
#include "solver/sparse_cholesky.h"
#include "solver/structure_builder.h"
#include "vigil/vigil.h"

namespace vigil::internal {

// The structure the solver builds, at a perturbed trajectory.
struct Structure {
  explicit Structure(Problem* p, int num_threads = 1)
      : problem(*p), layout(*p) {
    q = problem.StraightLine();
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 0.4);
    for (double& x : q.data()) x += noise(rng);
    problem.ApplyFixedPositions(&q);
    UpdateConstraintTerms(&problem, q);
    SolverStructure built =
        BuildSolverStructure(problem, layout, reachability, num_threads);
    jacobian = std::move(built.jacobian);
    rows = std::move(built.rows);
    jacobian->Evaluate(q, true, &values);
    rows->Transform(&values, true, &w);
  }
  // out = sum_c scale_c J_c^T v_c from the CSR pattern itself.
  std::vector<double> TransposeTimes(const std::vector<double>& v,
                                     const std::vector<double>& scale) const {
    std::vector<double> out(layout.num_variables(), 0.0);
    for (int c = 0; c < problem.num_constraints(); ++c) {
      for (int r = jacobian->function_row_begin(c);
           r < jacobian->function_row_end(c); ++r) {
        for (int k = jacobian->row_ptr()[r]; k < jacobian->row_ptr()[r + 1];
             ++k) {
          out[jacobian->column_index()[k]] +=
              scale[c] * values.jacobian[k] * v[r];
        }
      }
    }
    return out;
  }

  Problem& problem;
  Trajectory q;
  VariableLayout layout;
  Reachability reachability;
  std::unique_ptr<StackedJacobian> jacobian;
  std::unique_ptr<AdmmConstraints> rows;
  StackedValues values;
  std::vector<double> w;
};

}  // namespace vigil::internal

#endif  // VIGIL_TESTS_SUPPORT_SOLVER_STRUCTURE_H_

// The q-step of generalised ADMM (Eq. 7a): Levenberg-Marquardt on
//   F(q) = f(q) + sum_c rho_c / 2 |D_c(q) - t_c|^2,  t = z - u,
// with the Gauss-Newton normal matrix of the penalties, the objective's
// curvature blocks and J_r^T J_r of least-squares objective terms.
#ifndef VIGIL_SOLVER_Q_STEP_H_
#define VIGIL_SOLVER_Q_STEP_H_

#include <span>
#include <vector>

#include "solver/admm_constraints.h"
#include "solver/normal_matrix.h"
#include "solver/phase_timer.h"
#include "solver/sparse_cholesky.h"
#include "solver/stacked_jacobian.h"
#include "solver/variable_layout.h"
#include "vigil/problem.h"
#include "vigil/solver.h"

namespace vigil::internal {

// Everything computed at one trajectory.  F uses the ADMM values w of
// AdmmConstraints: F = f + sum_c rho_c / 2 |w_c - t_c|^2.
struct PointEvaluation {
  StackedValues stacked;            // D and J of constraints and residuals
  std::vector<double> admm_values;  // w(q): see AdmmConstraints
  double objective = 0.0;           // sum of objective-term costs
  double penalty = 0.0;             // sum_c rho_c / 2 |D_c - t_c|^2
  std::vector<double> gradient;     // dF/dx
  double objective_gradient_norm = 0.0, penalty_gradient_norm = 0.0;
  std::vector<double> curvature;  // objective blocks, trajectory layout
  std::vector<double> residual;   // w - t on ADMM rows
  std::vector<double> penalty_gradient;
  double total() const { return objective + penalty; }
};

struct QStepResult {
  int iterations = 0;       // accepted steps
  bool stationary = false;  // gradient small, or no decrease possible
  bool numerical_failure = false;
  double gradient_norm = 0.0;
  std::string message;
};

// The structure (Jacobian, normal matrix, factorisation) belongs to the
// caller; functions [0, num_constraints) of the Jacobian are constraints,
// the others residuals of least-squares objective terms.
class QStepSolver {
 public:
  QStepSolver(const Problem& problem, const VariableLayout& layout,
              const SolverOptions& options, PhaseTimes* times);

  // (Re)binds the structure after it was rebuilt.
  void Bind(const StackedJacobian* jacobian, const AdmmConstraints* admm,
            NormalMatrix* normal, SparseCholesky* cholesky);

  // Minimises F from *q (updated in place) with at most
  // options.max_inner_iterations accepted steps.
  QStepResult Run(std::span<const double> rho, std::span<const double> target,
                  Trajectory* q);

  // Evaluates F at q (derivatives too when asked).
  void Evaluate(const Trajectory& q, bool derivatives,
                std::span<const double> rho, std::span<const double> target,
                PointEvaluation* out) const;

  // The evaluation at the trajectory Run() returned.
  const PointEvaluation& current() const { return current_; }
  double damping() const { return lambda_; }

 private:
  bool Step(std::span<const double> rho, std::span<const double> target,
            Trajectory* q, QStepResult* result);
  double GradientTolerance() const;

  const Problem& problem_;
  const VariableLayout& layout_;
  const SolverOptions& options_;
  PhaseTimes* times_;
  const StackedJacobian* jacobian_ = nullptr;
  const AdmmConstraints* admm_ = nullptr;
  NormalMatrix* normal_ = nullptr;
  SparseCholesky* cholesky_ = nullptr;
  int num_constraints_ = 0;
  double lambda_;
  EvaluateOptions evaluate_options_;
  std::vector<double> term_weights_;
  // Scratch, sized once.
  mutable std::vector<double> trajectory_gradient_;
  std::vector<double> step_, h_step_, x_;
  PointEvaluation current_, trial_;
  Trajectory trial_q_;
};

bool AllFinite(std::span<const double> v);

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_Q_STEP_H_

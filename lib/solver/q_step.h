// The q-step (Eq. 7a with the z-step folded in): Levenberg-Marquardt on
//   F(q) = f(q) + sum_c rho_c / 2 dist(w_c(q) + u_c, Z_c)^2,
// the augmented Lagrangian minimised jointly over q and z (the minimising z
// is P(w + u)), so rows strictly inside their sets exert no pull.  The
// normal matrix holds, per violated term, rho_c r r^T with r = n^T J (n the
// unit vector of w + u - P(w + u) over the term's rows), the objective's
// curvature blocks and J_r^T J_r of least-squares objective terms; see
// docs/algorithm.md.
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
// AdmmConstraints: F = f + sum_c rho_c / 2 |w_c + u_c - P(w_c + u_c)|^2.
struct PointEvaluation {
  StackedValues stacked;            // D and J of constraints and residuals
  std::vector<double> admm_values;  // w(q): see AdmmConstraints
  double objective = 0.0;           // sum of objective-term costs
  double penalty = 0.0;             // sum_c rho_c / 2 dist(w_c + u_c)^2
  std::vector<double> objective_gradient;  // df/dx
  std::vector<double> gradient;            // dF/dx
  double objective_gradient_norm = 0.0, penalty_gradient_norm = 0.0;
  std::vector<double> shifted;   // w + u on ADMM rows
  std::vector<double> residual;  // w + u - P(w + u) on ADMM rows
  std::vector<double> penalty_gradient;
  std::vector<double> term_weights;  // rho_c on violated terms, else 0
  std::vector<double> normal_rows;   // n^T J per term (term columns)
  double total() const { return objective + penalty; }
};

struct QStepResult {
  int iterations = 0;  // accepted steps
  // |grad f + sum_c rho_c J~_c^T e_c| (the proximal term left out) within
  // tolerance at the end point, or no decrease possible from the start.
  bool stationary = false;
  bool numerical_failure = false;
  double gradient_norm = 0.0;
  // |grad F| at the q-step's start (with the current u: the Lagrangian's
  // stationarity) and the tolerance it is held to.
  double initial_gradient_ratio = 0.0;  // |grad F| / tolerance
  std::string message;
  // The gradient was within the caller's tolerance (QStepLimits) at the end,
  // or no decrease was possible.
  bool tolerance_met = false;
};

// What one Run() may spend and when it may stop: at most max_iterations
// accepted steps, ending once |grad F| <= gradient_tolerance.  A
// gradient_tolerance <= 0 means the options' stationarity test.
struct QStepLimits {
  int max_iterations = 0;
  double gradient_tolerance = 0.0;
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
  // options.max_inner_iterations accepted steps; u: the scaled duals.
  QStepResult Run(std::span<const double> rho, std::span<const double> u,
                  Trajectory* q);
  // The same within `limits`.
  QStepResult Run(std::span<const double> rho, std::span<const double> u,
                  Trajectory* q, const QStepLimits& limits);

  // Evaluates F at q (derivatives too when asked).
  void Evaluate(const Trajectory& q, bool derivatives,
                std::span<const double> rho, std::span<const double> u,
                PointEvaluation* out) const;

  // The evaluation at the trajectory Run() returned.
  const PointEvaluation& current() const { return current_; }
  double damping() const { return lambda_; }

 private:
  bool Step(std::span<const double> rho, std::span<const double> u,
            Trajectory* q, QStepResult* result);
  double GradientTolerance() const;
  double LagrangianGradientNorm(const Trajectory& q) const;
  void EvaluatePoint(const Trajectory& q, bool derivatives,
                     PointEvaluation* out) const;
  void EvaluatePenalty(std::span<const double> rho, std::span<const double> u,
                       bool derivatives, PointEvaluation* out) const;
  void EvaluateCurvature(const Trajectory& q);
  void MarkCurrent(const Trajectory& q);
  void AddProximal(const Trajectory& q, bool derivatives,
                   PointEvaluation* out) const;
  void PenaltyCurvature(std::span<const double> rho,
                        PointEvaluation* out) const;
  void DampingScale(std::span<const double> rho);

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
  std::vector<unsigned char> rank_one_;  // constraint terms: n^T J rows
  // Scratch, sized once.
  std::vector<double> damping_scale_;
  mutable std::vector<double> trajectory_gradient_;
  std::vector<double> step_, h_step_, x_;
  PointEvaluation current_, trial_;
  Trajectory trial_q_;
  // The objective's curvature blocks (trajectory layout), evaluated once
  // per q-step at its starting point and kept for its inner steps.
  std::vector<double> curvature_;
  // current_ holds the point part at current_q_ (reused by the next Run).
  Trajectory current_q_;
  bool current_valid_ = false;
  double proximal_ = 0.0;
  std::vector<double> start_x_;
  mutable std::vector<double> prox_x_;
};

bool AllFinite(std::span<const double> v);

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_Q_STEP_H_

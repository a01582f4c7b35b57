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

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "solver/admm_constraints.h"
#include "solver/levenberg_marquardt_damping.h"
#include "solver/normal_matrix.h"
#include "solver/phase_timer.h"
#include "solver/quasi_newton_correction.h"
#include "solver/sparse_cholesky.h"
#include "solver/stacked_jacobian.h"
#include "solver/stop_condition.h"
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
  // rho_c |e| / |v| on violated terms of balls centred at 0 (else 0): the
  // tangential curvature of rho_c / 2 dist(v, ball)^2, whose normal part
  // term_weights then holds as rho_c (1 - |e| / |v|).
  std::vector<double> tangent_weights;
  std::vector<double> normal_rows;  // n^T J per term (term columns)
  double total() const { return objective + penalty; }
};

// Why a q-step ended.  The last four are numerical failures.
enum class QStepTermination {
  kIterationLimit,       // max_inner_iterations accepted steps
  kStationary,           // the gradient of F within tolerance
  kNoDecrease,           // every affordable trial rejected, or pred <= 0
  kEvaluationBudget,     // max_inner_evaluations used up
  kNonFiniteStart,       // the start's values or derivatives not finite
  kNotPositiveDefinite,  // every damped factorisation CHOLMOD_NOT_POSDEF
  kNonFiniteTrials,      // every trial point non-finite
  kLinearSolveFailed,    // CHOLMOD's solve failed or gave non-finite values
  kStopped,              // the stop condition fired (time limit, signal)
};

bool IsNumericalFailure(QStepTermination termination);

struct QStepResult {
  QStepTermination termination = QStepTermination::kIterationLimit;
  int iterations = 0;  // accepted steps
  int objective_evaluations = 0;
  // |grad f + sum_c rho_c J~_c^T e_c| (the proximal term left out) within
  // tolerance at the end point, or no decrease possible from the start.
  bool stationary = false;
  bool numerical_failure = false;
  // The stop condition fired: the q-step ended before a factorisation or
  // trial evaluation, at its last accepted point.
  bool stopped = false;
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

  // Evaluates F at q with its curvature and assembles the first step's
  // undamped model into the bound NormalMatrix, as Run() does; false when
  // the values or derivatives at q are not finite.
  bool BuildModel(std::span<const double> rho, std::span<const double> u,
                  const Trajectory& q);

  // Evaluates F at q (derivatives too when asked).
  void Evaluate(const Trajectory& q, bool derivatives,
                std::span<const double> rho, std::span<const double> u,
                PointEvaluation* out) const;

  // Checked before every factorisation and trial evaluation; null = never.
  // Its flag also cancels objective evaluations under way (a cancelled
  // evaluation is discarded: the q-step then ends stopped).
  void SetStopCondition(StopCondition* stop) {
    stop_ = stop;
    evaluate_options_.cancel = stop != nullptr ? stop->flag() : nullptr;
  }

  // The evaluation at the trajectory Run() returned.
  const PointEvaluation& current() const { return current_; }
  double damping() const { return damping_.lambda(); }
  void set_damping(double lambda) { damping_.set_lambda(lambda); }
  // A warm start's view of the last q-step's end point, which the outer
  // loop reads before the next q-step (its gradient norms); the point
  // itself is evaluated again by that q-step.
  void RestoreGradientNorms(double objective, double penalty) {
    current_.objective_gradient_norm = objective;
    current_.penalty_gradient_norm = penalty;
  }
  const QuasiNewtonCorrection& quasi_newton() const { return quasi_newton_; }

 private:
  // The trial of one damped solve: F's predicted and actual decrease.
  struct Trial {
    bool finite = false;
    double predicted = 0.0, actual = 0.0;
  };

  // Evaluates the start; nullopt when it is finite and no stop was asked.
  std::optional<QStepTermination> Start(std::span<const double> rho,
                                        std::span<const double> u,
                                        const Trajectory& q,
                                        QStepResult* result);
  bool StopRequested() const;
  // One accepted step (nullopt), else why none was.
  std::optional<QStepTermination> Step(std::span<const double> rho,
                                       std::span<const double> u, Trajectory* q,
                                       QStepResult* result);
  void AssembleModel(std::span<const double> rho);
  // step_ = -B_d^{-1} g; nullopt on success.
  std::optional<QStepTermination> SolveDamped();
  Trial TryStep(std::span<const double> rho, std::span<const double> u,
                const Trajectory& q, QStepResult* result);
  void AcceptTrial(double gain, Trajectory* q);
  void CurvatureTimes(const double* x, double* y) const;
  bool CanEvaluate(const QStepResult& result) const {
    return options_.max_inner_evaluations == 0 ||
           result.objective_evaluations < options_.max_inner_evaluations;
  }
  void Finish(const Trajectory& q, const QStepLimits& limits,
              QStepResult* result);
  // The gradient tolerance of one Run(): the caller's, else the options'.
  double Tolerance(const QStepLimits& limits) const;
  std::string FailureMessage(QStepTermination termination) const;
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
  StopCondition* stop_ = nullptr;
  const StackedJacobian* jacobian_ = nullptr;
  const AdmmConstraints* admm_ = nullptr;
  NormalMatrix* normal_ = nullptr;
  SparseCholesky* cholesky_ = nullptr;
  int num_constraints_ = 0;
  LevenbergMarquardtDamping damping_;
  QuasiNewtonCorrection quasi_newton_;
  bool use_correction_ = false;  // in the current damped solve
  EvaluateOptions evaluate_options_;
  std::vector<unsigned char> rank_one_;  // constraint terms: n^T J rows
  // Per constraint: its terms' sets are balls centred at 0 (travel bounds,
  // meetings), whose distance has a known tangential curvature.
  std::vector<unsigned char> ball_;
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

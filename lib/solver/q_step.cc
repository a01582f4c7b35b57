#include "solver/q_step.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "common/vector_norms.h"
#include "constraints/builtin_kind.h"
#include "vigil/constraints.h"

namespace vigil::internal {
namespace {

constexpr double kDiagonalFloor = 1e-12;

LevenbergMarquardtDamping::Options DampingOptions(
    const SolverOptions& options) {
  LevenbergMarquardtDamping::Options out;
  out.initial = options.initial_damping;
  // Under an evaluation budget a rejection cannot afford the many
  // doublings that lift lambda from near its minimum.
  out.reject_floor = options.max_inner_evaluations > 0 ? 1e-3 : 0.0;
  return out;
}

}  // namespace

bool IsNumericalFailure(QStepTermination termination) {
  switch (termination) {
    case QStepTermination::kNonFiniteStart:
    case QStepTermination::kNotPositiveDefinite:
    case QStepTermination::kNonFiniteTrials:
    case QStepTermination::kLinearSolveFailed:
      return true;
    default:
      return false;
  }
}

bool AllFinite(std::span<const double> v) {
  for (const double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

QStepSolver::QStepSolver(const Problem& problem, const VariableLayout& layout,
                         const SolverOptions& options, PhaseTimes* times)
    : problem_(problem),
      layout_(layout),
      options_(options),
      times_(times),
      damping_(DampingOptions(options)),
      quasi_newton_(layout.num_variables(), options.quasi_newton_memory),
      trajectory_gradient_(problem.NewTrajectory().data().size()),
      step_(layout.num_variables()),
      h_step_(layout.num_variables()),
      x_(layout.num_variables()),
      trial_q_(problem.NewTrajectory()),
      start_x_(layout.num_variables()),
      prox_x_(layout.num_variables()) {
  evaluate_options_.num_threads = options.num_threads;
  proximal_ = options.proximal_weight;
}

void QStepSolver::MarkCurrent(const Trajectory& q) {
  current_q_ = q;
  current_valid_ = true;
}

void QStepSolver::Bind(const StackedJacobian* jacobian,
                       const AdmmConstraints* admm, NormalMatrix* normal,
                       SparseCholesky* cholesky) {
  jacobian_ = jacobian;
  admm_ = admm;
  normal_ = normal;
  cholesky_ = cholesky;
  num_constraints_ = admm->num_constraints();
  rank_one_.assign(jacobian->num_terms(), 0);
  for (int g = 0; g < jacobian->num_terms(); ++g) {
    rank_one_[g] = jacobian->term(g).function < num_constraints_ ? 1 : 0;
  }
  ball_.assign(num_constraints_, 0);
  for (int c = 0; options_.ball_tangential_curvature && c < num_constraints_;
       ++c) {
    const Constraint& constraint = problem_.constraint(c);
    ball_[c] =
        KindIf<TravelBoundSpec>(constraint) || KindIf<MeetingSpec>(constraint)
            ? 1
            : 0;
  }
  damping_scale_.assign(layout_.num_variables(), 0.0);
  current_valid_ = false;
}

void QStepSolver::Evaluate(const Trajectory& q, bool derivatives,
                           std::span<const double> rho,
                           std::span<const double> u,
                           PointEvaluation* out) const {
  EvaluatePoint(q, derivatives, out);
  EvaluatePenalty(rho, u, derivatives, out);
  AddProximal(q, derivatives, out);
}

// sigma/2 |x - x_k|^2, x_k the q-step's start: a proximal term that keeps
// the outer iterates from jumping (it vanishes at a fixed point).
void QStepSolver::AddProximal(const Trajectory& q, bool derivatives,
                              PointEvaluation* out) const {
  if (proximal_ == 0.0) return;
  layout_.Gather(q, prox_x_.data());
  double sq = 0.0;
  for (size_t i = 0; i < prox_x_.size(); ++i) {
    const double d = prox_x_[i] - start_x_[i];
    sq += d * d;
    if (derivatives) out->gradient[i] += proximal_ * d;
  }
  out->penalty += 0.5 * proximal_ * sq;
}

// The parts of an evaluation that do not depend on rho and u: D, J, w, f
// and grad f.
void QStepSolver::EvaluatePoint(const Trajectory& q, bool derivatives,
                                PointEvaluation* out) const {
  {
    ScopedTimer timer(&times_->jacobian);
    jacobian_->Evaluate(q, derivatives, &out->stacked);
    admm_->Transform(&out->stacked, derivatives, &out->admm_values);
  }
  ScopedTimer timer(&times_->objective);
  std::fill(trajectory_gradient_.begin(), trajectory_gradient_.end(), 0.0);
  out->objective = 0.0;
  for (int i = 0; i < problem_.num_objective_terms(); ++i) {
    out->objective += problem_.objective_term(i).Evaluate(
        q, derivatives ? trajectory_gradient_.data() : nullptr,
        evaluate_options_);
  }
  if (!derivatives) return;
  out->objective_gradient.assign(layout_.num_variables(), 0.0);
  layout_.GatherVector(trajectory_gradient_.data(),
                       out->objective_gradient.data());
  out->objective_gradient_norm = Norm(out->objective_gradient);
}

// The objective's curvature blocks at q, into curvature_.
void QStepSolver::EvaluateCurvature(const Trajectory& q) {
  ScopedTimer timer(&times_->objective);
  curvature_.assign(trajectory_gradient_.size() * layout_.dimension(), 0.0);
  for (int i = 0; i < problem_.num_objective_terms(); ++i) {
    problem_.objective_term(i).AddCurvature(q, curvature_.data(),
                                            evaluate_options_);
  }
}

// Penalty residuals e = v - P(v), v = w + u, on the ADMM rows, the penalty,
// and (with derivatives) the gradient of F and the penalty's curvature.
void QStepSolver::EvaluatePenalty(std::span<const double> rho,
                                  std::span<const double> u, bool derivatives,
                                  PointEvaluation* out) const {
  const std::vector<double>& w = out->admm_values;
  out->shifted.resize(w.size());
  out->residual.resize(w.size());
  for (size_t r = 0; r < w.size(); ++r) out->shifted[r] = w[r] + u[r];
  {
    ScopedTimer timer(&times_->projection);
    admm_->Project(out->shifted.data(), out->residual.data());
  }
  out->penalty = 0.0;
  for (int c = 0; c < num_constraints_; ++c) {
    double sum = 0.0;
    for (int r = admm_->row_begin(c); r < admm_->row_end(c); ++r) {
      out->residual[r] = out->shifted[r] - out->residual[r];
      sum += out->residual[r] * out->residual[r];
    }
    out->penalty += 0.5 * rho[c] * sum;
  }
  if (!derivatives) return;
  const int n = layout_.num_variables();
  PenaltyCurvature(rho, out);
  out->penalty_gradient.assign(n, 0.0);
  for (int c = 0; c < num_constraints_; ++c) {
    admm_->TransposeMultiplyAdd(out->stacked, c, rho[c], out->residual.data(),
                                out->penalty_gradient.data());
  }
  out->penalty_gradient_norm = Norm(out->penalty_gradient);
  out->gradient.resize(n);
  for (int i = 0; i < n; ++i) {
    out->gradient[i] = out->objective_gradient[i] + out->penalty_gradient[i];
  }
}

// Per constraint term: weight rho_c and row n^T J when the term's part of
// v - P(v) is non-zero (the Gauss-Newton matrix of rho/2 dist^2 along the
// normal, exact for half-spaces and, at the boundary, for balls), else 0.
// Scalar rows' blocks already hold n^T J in row 0.
void QStepSolver::PenaltyCurvature(std::span<const double> rho,
                                   PointEvaluation* out) const {
  const int num_terms = jacobian_->num_terms();
  out->term_weights.assign(num_terms, 1.0);
  out->tangent_weights.assign(num_terms, 0.0);
  out->normal_rows.resize(jacobian_->num_term_columns());
  for (int g = 0; g < num_terms; ++g) {
    const auto& term = jacobian_->term(g);
    const int c = term.function;
    if (c >= num_constraints_) continue;  // least-squares objective term
    const int k = term.num_columns;
    const double* block = out->stacked.jacobian.data() + term.block_begin;
    double* row = out->normal_rows.data() + term.column_begin;
    if (admm_->scalar(c)) {
      const bool active = out->residual[admm_->row_begin(c)] != 0.0;
      out->term_weights[g] = active ? rho[c] : 0.0;
      std::copy_n(block, k, row);
      continue;
    }
    const double* e = out->residual.data() + admm_->row_begin(c) +
                      (term.row_begin - jacobian_->function_row_begin(c));
    double sq = 0.0;
    for (int r = 0; r < term.rows; ++r) sq += e[r] * e[r];
    if (sq == 0.0) {
      out->term_weights[g] = 0.0;
      continue;
    }
    out->term_weights[g] = rho[c];
    if (ball_[c]) {
      const double* v = out->shifted.data() + (e - out->residual.data());
      double vv = 0.0;
      for (int r = 0; r < term.rows; ++r) vv += v[r] * v[r];
      const double ratio = std::min(1.0, std::sqrt(sq / vv));
      out->term_weights[g] = rho[c] * (1.0 - ratio);
      out->tangent_weights[g] = rho[c] * ratio;
    }
    const double inv = 1.0 / std::sqrt(sq);
    for (int i = 0; i < k; ++i) {
      double sum = 0.0;
      for (int r = 0; r < term.rows; ++r) sum += e[r] * block[r * k + i];
      row[i] = sum * inv;
    }
  }
}

// The Marquardt scale: the diagonal of the full Gauss-Newton matrix (every
// constraint term at rho_c, active or not), so that directions only
// inactive rows see are still damped in metres.
void QStepSolver::DampingScale(std::span<const double> rho) {
  std::fill(damping_scale_.begin(), damping_scale_.end(), 0.0);
  for (int g = 0; g < jacobian_->num_terms(); ++g) {
    const auto& term = jacobian_->term(g);
    const double weight =
        term.function < num_constraints_ ? rho[term.function] : 1.0;
    const int k = term.num_columns;
    const double* block = current_.stacked.jacobian.data() + term.block_begin;
    const auto columns = jacobian_->term_columns(g);
    for (int i = 0; i < k; ++i) {
      double sum = 0.0;
      for (int r = 0; r < term.rows; ++r) {
        sum += block[r * k + i] * block[r * k + i];
      }
      damping_scale_[columns[i]] += weight * sum;
    }
  }
}

double QStepSolver::GradientTolerance() const {
  return options_.dual_tolerance_abs * std::sqrt(layout_.num_variables()) +
         options_.dual_tolerance_rel *
             std::max(current_.objective_gradient_norm,
                      current_.penalty_gradient_norm);
}

// Evaluates F, its gradient and the objective's curvature at the q-step's
// start (the point part is reused when q is where the last q-step ended,
// the usual case: only rho and u changed).
// The stop condition is checked between the start's evaluations too: each
// costs about an objective evaluation, the longest wait for a stop.
std::optional<QStepTermination> QStepSolver::Start(std::span<const double> rho,
                                                   std::span<const double> u,
                                                   const Trajectory& q,
                                                   QStepResult* result) {
  if (!current_valid_ || current_q_.data() != q.data()) {
    EvaluatePoint(q, true, &current_);
    ++result->objective_evaluations;
    if (StopRequested()) return QStepTermination::kStopped;
  }
  EvaluatePenalty(rho, u, true, &current_);
  layout_.Gather(q, start_x_.data());
  EvaluateCurvature(q);
  ++result->objective_evaluations;
  current_valid_ = false;
  if (StopRequested()) return QStepTermination::kStopped;
  if (std::isfinite(current_.total()) && AllFinite(current_.gradient) &&
      AllFinite(curvature_) && AllFinite(current_.stacked.jacobian)) {
    return std::nullopt;
  }
  return QStepTermination::kNonFiniteStart;
}

bool QStepSolver::StopRequested() const {
  return stop_ != nullptr && stop_->Check() != StopReason::kNone;
}

bool QStepSolver::BuildModel(std::span<const double> rho,
                             std::span<const double> u, const Trajectory& q) {
  QStepResult unused;
  if (Start(rho, u, q, &unused).has_value()) return false;
  AssembleModel(rho);
  return true;
}

QStepResult QStepSolver::Run(std::span<const double> rho,
                             std::span<const double> u, Trajectory* q) {
  return Run(rho, u, q, QStepLimits{options_.max_inner_iterations, 0.0});
}

QStepResult QStepSolver::Run(std::span<const double> rho,
                             std::span<const double> u, Trajectory* q,
                             const QStepLimits& limits) {
  QStepResult result;
  if (StopRequested()) {
    result.termination = QStepTermination::kStopped;
    result.stopped = true;
    return result;
  }
  damping_.StartQStep();
  if (const auto failed = Start(rho, u, *q, &result)) {
    result.termination = *failed;
    // A stop before the start was evaluated leaves current_ stale: the
    // q-step ends without marking it.
    result.stopped = *failed == QStepTermination::kStopped;
    if (!result.stopped) Finish(*q, limits, &result);
    return result;
  }
  result.initial_gradient_ratio = Norm(current_.gradient) / GradientTolerance();
  result.termination = QStepTermination::kIterationLimit;
  for (int it = 0; it < limits.max_iterations; ++it) {
    result.gradient_norm = Norm(current_.gradient);
    if (result.gradient_norm <= Tolerance(limits)) {
      result.termination = QStepTermination::kStationary;
      break;
    }
    if (!CanEvaluate(result)) {
      result.termination = QStepTermination::kEvaluationBudget;
      break;
    }
    if (const auto end = Step(rho, u, q, &result)) {
      result.termination = *end;
      break;
    }
    ++result.iterations;
  }
  Finish(*q, limits, &result);
  return result;
}

double QStepSolver::Tolerance(const QStepLimits& limits) const {
  return limits.gradient_tolerance > 0.0 ? limits.gradient_tolerance
                                         : GradientTolerance();
}

// Stationarity of the Lagrangian, not of F: the proximal term's gradient
// sigma (x - x_k) is left out, or a q-step that moved (the proximal term
// balancing the objective's pull) would look stationary.  A q-step that
// found no decrease at all (stalled at x_k) still counts.
std::string QStepSolver::FailureMessage(QStepTermination termination) const {
  switch (termination) {
    case QStepTermination::kNotPositiveDefinite:
      // No step was ever tried, so nothing says the point is stationary.
      return "the q-step's normal matrix stayed not positive definite "
             "(CHOLMOD_NOT_POSDEF) after " +
             std::to_string(options_.max_damping_retries) + " damping raises";
    case QStepTermination::kNonFiniteTrials:
      return "non-finite objective or constraint values at every trial point";
    case QStepTermination::kLinearSolveFailed:
      return "linear solve failed: " + cholesky_->last_error();
    default:
      return "non-finite objective, constraint value or derivative";
  }
}

void QStepSolver::Finish(const Trajectory& q, const QStepLimits& limits,
                         QStepResult* result) {
  MarkCurrent(q);
  result->stopped = result->termination == QStepTermination::kStopped;
  result->numerical_failure = IsNumericalFailure(result->termination);
  if (result->numerical_failure) {
    result->message = FailureMessage(result->termination);
    return;
  }
  // The caller's looser tolerance never marks a point stationary by itself.
  const bool no_decrease = result->termination == QStepTermination::kNoDecrease;
  const bool within_own_test =
      result->termination == QStepTermination::kStationary &&
      limits.gradient_tolerance <= 0.0;
  const bool stalled_at_start =
      result->iterations == 0 && (no_decrease || within_own_test);
  result->gradient_norm = LagrangianGradientNorm(q);
  result->stationary =
      stalled_at_start || result->gradient_norm <= GradientTolerance();
  result->tolerance_met =
      no_decrease || result->gradient_norm <= Tolerance(limits);
}

// |grad F - sigma (x - x_k)| at q, the current point.
double QStepSolver::LagrangianGradientNorm(const Trajectory& q) const {
  if (proximal_ == 0.0) return Norm(current_.gradient);
  layout_.Gather(q, prox_x_.data());
  double sq = 0.0;
  for (size_t i = 0; i < prox_x_.size(); ++i) {
    const double g =
        current_.gradient[i] - proximal_ * (prox_x_[i] - start_x_[i]);
    sq += g * g;
  }
  return std::sqrt(sq);
}

// The undamped model at current_: the sparse part (penalty, curvature
// blocks, sigma I) in normal_, the quasi-Newton correction built on it.
void QStepSolver::AssembleModel(std::span<const double> rho) {
  ScopedTimer timer(&times_->normal_assembly);
  normal_->Assemble(*jacobian_, current_.stacked, current_.term_weights,
                    rank_one_, current_.normal_rows.data(), curvature_.data(),
                    layout_, current_.tangent_weights);
  normal_->AddToDiagonal(proximal_);
  DampingScale(rho);
  if (quasi_newton_.memory() == 0) return;
  quasi_newton_.Update(
      [this](const double* x, double* y) { normal_->MultiplyBase(x, y); },
      [this](const double* x, double* y) { CurvatureTimes(x, y); });
}

// One accepted Levenberg-Marquardt step, raising the damping after rejected
// trials; at most max_damping_retries raises and the evaluation budget.
std::optional<QStepTermination> QStepSolver::Step(std::span<const double> rho,
                                                  std::span<const double> u,
                                                  Trajectory* q,
                                                  QStepResult* result) {
  AssembleModel(rho);
  damping_.StartStep();
  int trials = 0, non_finite = 0;
  for (int attempt = 0; attempt <= options_.max_damping_retries; ++attempt) {
    // Out of evaluations before the retries: no claim of stationarity.
    if (!CanEvaluate(*result)) return QStepTermination::kEvaluationBudget;
    if (stop_ != nullptr &&
        stop_->WouldOverrun(cholesky_->PredictedFactorSeconds(),
                            "the next factorisation")) {
      return QStepTermination::kStopped;
    }
    if (const auto failed = SolveDamped()) {
      if (*failed != QStepTermination::kNotPositiveDefinite) return failed;
      damping_.NotPositiveDefinite();
      continue;
    }
    if (StopRequested()) return QStepTermination::kStopped;
    const Trial trial = TryStep(rho, u, *q, result);
    ++trials;
    if (StopRequested()) return QStepTermination::kStopped;  // maybe cut short
    if (trial.finite && damping_.Accepts(trial.actual, trial.predicted)) {
      AcceptTrial(trial.actual / trial.predicted, q);
      return std::nullopt;
    }
    if (!trial.finite) {
      ++non_finite;
    } else if (trial.predicted <= 0.0 || trial.actual == 0.0) {
      return QStepTermination::kNoDecrease;  // stationary to round-off
    }
    damping_.Reject();
  }
  if (trials == 0) return QStepTermination::kNotPositiveDefinite;
  // Non-finite however short the step: the functions are broken here.
  if (non_finite == trials) return QStepTermination::kNonFiniteTrials;
  return QStepTermination::kNoDecrease;  // even with large damping
}

// Factorises A_d = A + lambda diag and solves B_d step = -g, B_d the model
// with the quasi-Newton correction when it gives a descent direction.
std::optional<QStepTermination> QStepSolver::SolveDamped() {
  const int n = layout_.num_variables();
  normal_->SetDamping(damping_.lambda(), kDiagonalFloor, 0.0,
                      damping_scale_.data());
  ScopedTimer timer(&times_->factorization);
  ++times_->num_factorizations;
  const FactorizationResult status =
      cholesky_->Factorize(normal_->values().data());
  if (status == FactorizationResult::kNotPositiveDefinite) {
    return QStepTermination::kNotPositiveDefinite;
  }
  for (int i = 0; i < n; ++i) step_[i] = -current_.gradient[i];
  if (status != FactorizationResult::kSuccess ||
      !cholesky_->Solve(step_.data(), step_.data()) || !AllFinite(step_)) {
    return QStepTermination::kLinearSolveFailed;
  }
  use_correction_ = quasi_newton_.num_used() > 0 &&
                    quasi_newton_.PrepareSolve(
                        [this](double* x) { return cholesky_->Solve(x, x); });
  if (!use_correction_) return std::nullopt;
  x_ = step_;  // the sparse model's step, kept as the fallback
  quasi_newton_.CorrectSolve(step_.data());
  if (!AllFinite(step_) || Dot(step_, current_.gradient) >= 0.0) {
    step_ = x_;
    use_correction_ = false;
  }
  return std::nullopt;
}

// Evaluates F at q + step_ into trial_q_ / trial_.
QStepSolver::Trial QStepSolver::TryStep(std::span<const double> rho,
                                        std::span<const double> u,
                                        const Trajectory& q,
                                        QStepResult* result) {
  const int n = layout_.num_variables();
  normal_->MultiplyBase(step_.data(), h_step_.data());
  if (use_correction_) {
    quasi_newton_.AddCorrection(step_.data(), h_step_.data());
  }
  Trial trial;
  trial.predicted =
      -(Dot(current_.gradient, step_) + 0.5 * Dot(step_, h_step_));
  layout_.Gather(q, x_.data());
  for (int i = 0; i < n; ++i) x_[i] += step_[i];
  trial_q_ = q;
  layout_.Scatter(x_.data(), &trial_q_);
  Evaluate(trial_q_, true, rho, u, &trial_);
  ++result->objective_evaluations;
  trial.actual = current_.total() - trial_.total();
  trial.finite = std::isfinite(trial_.total()) && AllFinite(trial_.gradient) &&
                 AllFinite(trial_.stacked.jacobian);
  return trial;
}

// Moves to the trial point and records the step and the objective's
// gradient change for the quasi-Newton correction.
void QStepSolver::AcceptTrial(double gain, Trajectory* q) {
  damping_.Accept(gain);
  if (quasi_newton_.memory() > 0) {
    for (size_t i = 0; i < h_step_.size(); ++i) {
      h_step_[i] =
          trial_.objective_gradient[i] - current_.objective_gradient[i];
    }
    quasi_newton_.AddPair(step_, h_step_);
  }
  std::swap(current_, trial_);
  std::swap(*q, trial_q_);
}

// y = C x, C the frozen curvature blocks (upper triangles, mirrored).
void QStepSolver::CurvatureTimes(const double* x, double* y) const {
  const int dim = layout_.dimension();
  std::fill_n(y, layout_.num_variables(), 0.0);
  for (int p = 0; p < layout_.num_free_positions(); ++p) {
    const double* block =
        curvature_.data() + layout_.trajectory_offset(p) * dim;
    for (int a = 0; a < dim; ++a) {
      for (int b = 0; b < dim; ++b) {
        const double c = a <= b ? block[a * dim + b] : block[b * dim + a];
        y[p * dim + a] += c * x[p * dim + b];
      }
    }
  }
}

}  // namespace vigil::internal

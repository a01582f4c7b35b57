#include "solver/q_step.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace vigil::internal {
namespace {

constexpr double kMinDamping = 1e-12;
constexpr double kMaxDamping = 1e12;
constexpr double kDiagonalFloor = 1e-12;
constexpr double kMinGainRatio = 1e-3;
// Each q-step starts with at most this damping: after a stalled q-step
// (every trial rejected) lambda would otherwise stay at its cap, and all
// later q-steps would stall too.
constexpr double kMaxStartDamping = 1.0;

double Dot(std::span<const double> a, std::span<const double> b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += a[i] * b[i];
  return sum;
}

double Norm(std::span<const double> a) { return std::sqrt(Dot(a, a)); }

}  // namespace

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
      lambda_(options.initial_damping),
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

QStepResult QStepSolver::Run(std::span<const double> rho,
                             std::span<const double> u, Trajectory* q) {
  return Run(rho, u, q, QStepLimits{options_.max_inner_iterations, 0.0});
}

QStepResult QStepSolver::Run(std::span<const double> rho,
                             std::span<const double> u, Trajectory* q,
                             const QStepLimits& limits) {
  QStepResult result;
  lambda_ = std::min(lambda_, kMaxStartDamping);
  // The point part of the evaluation is reused when q is where the last
  // q-step ended (the usual case): only rho and u changed.
  if (!current_valid_ || current_q_.data() != q->data()) {
    EvaluatePoint(*q, true, &current_);
  }
  EvaluatePenalty(rho, u, true, &current_);
  layout_.Gather(*q, start_x_.data());
  EvaluateCurvature(*q);
  current_valid_ = false;
  if (!std::isfinite(current_.total()) || !AllFinite(current_.gradient) ||
      !AllFinite(curvature_) || !AllFinite(current_.stacked.jacobian)) {
    result.numerical_failure = true;
    result.message = "non-finite objective, constraint value or derivative";
    return result;
  }
  result.initial_gradient_ratio = Norm(current_.gradient) / GradientTolerance();
  const auto tolerance = [&] {
    return limits.gradient_tolerance > 0.0 ? limits.gradient_tolerance
                                           : GradientTolerance();
  };
  bool within = false;
  for (int it = 0; it < limits.max_iterations; ++it) {
    result.gradient_norm = Norm(current_.gradient);
    if (result.gradient_norm <= tolerance()) {
      within = true;
      break;
    }
    if (!Step(rho, u, q, &result)) break;
    ++result.iterations;
  }
  MarkCurrent(*q);
  if (result.numerical_failure) return result;
  // Stationarity of the Lagrangian, not of F: the proximal term's gradient
  // sigma (x - x_k) is left out, or a q-step that moved (the proximal term
  // balancing the objective's pull) would look stationary.  A step that
  // found no decrease at all (stalled at x_k) still counts.
  // result.stationary is set by Step only: no decrease possible.  The
  // caller's looser tolerance never marks a point stationary by itself.
  const bool no_decrease = result.stationary;
  const bool own_test = limits.gradient_tolerance <= 0.0;
  const bool stalled_at_start =
      result.iterations == 0 && (no_decrease || (within && own_test));
  result.gradient_norm = LagrangianGradientNorm(*q);
  result.stationary =
      stalled_at_start || result.gradient_norm <= GradientTolerance();
  result.tolerance_met = no_decrease || result.gradient_norm <= tolerance();
  return result;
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

// One accepted Levenberg-Marquardt step, raising the damping after rejected
// trials.  Returns false when no step was accepted (stalled or failed).
bool QStepSolver::Step(std::span<const double> rho, std::span<const double> u,
                       Trajectory* q, QStepResult* result) {
  const int n = layout_.num_variables();
  normal_->Assemble(*jacobian_, current_.stacked, current_.term_weights,
                    rank_one_, current_.normal_rows.data(), curvature_.data(),
                    layout_);
  normal_->AddToDiagonal(proximal_);
  DampingScale(rho);
  double growth = 2.0;
  bool all_non_finite = true;
  int trials = 0;
  for (int attempt = 0; attempt <= options_.max_damping_retries; ++attempt) {
    normal_->SetDamping(lambda_, kDiagonalFloor, 0.0, damping_scale_.data());
    FactorizationResult status;
    {
      ScopedTimer timer(&times_->factorization);
      ++times_->num_factorizations;
      status = cholesky_->Factorize(normal_->values().data());
      if (status == FactorizationResult::kSuccess) {
        for (int i = 0; i < n; ++i) step_[i] = -current_.gradient[i];
        if (!cholesky_->Solve(step_.data(), step_.data())) {
          status = FactorizationResult::kFailure;
        }
      }
    }
    if (status == FactorizationResult::kNotPositiveDefinite) {
      lambda_ = std::min(kMaxDamping, lambda_ * 10.0);
      continue;
    }
    if (status == FactorizationResult::kFailure || !AllFinite(step_)) {
      result->numerical_failure = true;
      result->message = "linear solve failed: " + cholesky_->last_error();
      return false;
    }
    normal_->MultiplyBase(step_.data(), h_step_.data());
    const double predicted =
        -(Dot(current_.gradient, step_) + 0.5 * Dot(step_, h_step_));
    layout_.Gather(*q, x_.data());
    for (int i = 0; i < n; ++i) x_[i] += step_[i];
    trial_q_ = *q;
    layout_.Scatter(x_.data(), &trial_q_);
    Evaluate(trial_q_, true, rho, u, &trial_);
    const double actual = current_.total() - trial_.total();
    const bool finite = std::isfinite(trial_.total()) &&
                        AllFinite(trial_.gradient) &&
                        AllFinite(trial_.stacked.jacobian);
    if (finite && predicted > 0.0 && actual > kMinGainRatio * predicted) {
      const double gain = actual / predicted;
      lambda_ = std::max(
          kMinDamping,
          lambda_ * std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * gain - 1.0, 3.0)));
      std::swap(current_, trial_);
      std::swap(*q, trial_q_);
      return true;
    }
    all_non_finite &= !finite;
    ++trials;
    if (finite && (predicted <= 0.0 || actual == 0.0)) {
      // The model predicts no decrease: the point is stationary to round-off.
      result->stationary = true;
      return false;
    }
    lambda_ = std::min(kMaxDamping, lambda_ * growth);
    growth *= 2.0;
  }
  if (trials > 0 && all_non_finite) {
    // Non-finite however short the step: the functions are broken here
    // (the current point itself may be reused from an earlier evaluation).
    result->numerical_failure = true;
    result->message =
        "non-finite objective or constraint values at every trial point";
    return false;
  }
  if (trials == 0) {
    // Every factorisation was CHOLMOD_NOT_POSDEF: no step was ever tried,
    // so nothing says the point is stationary (finding A3).
    result->numerical_failure = true;
    result->message =
        "the q-step's normal matrix stayed not positive definite "
        "(CHOLMOD_NOT_POSDEF) after " +
        std::to_string(options_.max_damping_retries) + " damping raises";
    return false;
  }
  result->stationary = true;  // no decrease found even with large damping
  return false;
}

}  // namespace vigil::internal

#include "solver/q_step.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace vigil::internal {
namespace {

constexpr double kMinDamping = 1e-12;
constexpr double kMaxDamping = 1e12;
constexpr double kDiagonalFloor = 1e-12;
constexpr double kMinGainRatio = 1e-3;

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
      trial_q_(problem.NewTrajectory()) {
  evaluate_options_.num_threads = options.num_threads;
}

void QStepSolver::Bind(const StackedJacobian* jacobian,
                       const AdmmConstraints* admm, NormalMatrix* normal,
                       SparseCholesky* cholesky) {
  jacobian_ = jacobian;
  admm_ = admm;
  normal_ = normal;
  cholesky_ = cholesky;
  num_constraints_ = admm->num_constraints();
  term_weights_.assign(jacobian->num_terms(), 1.0);
}

void QStepSolver::Evaluate(const Trajectory& q, bool derivatives,
                           std::span<const double> rho,
                           std::span<const double> target,
                           PointEvaluation* out) const {
  {
    ScopedTimer timer(&times_->jacobian);
    jacobian_->Evaluate(q, derivatives, &out->stacked);
    admm_->Transform(&out->stacked, derivatives, &out->admm_values);
  }
  const int n = layout_.num_variables();
  {
    ScopedTimer timer(&times_->objective);
    std::fill(trajectory_gradient_.begin(), trajectory_gradient_.end(), 0.0);
    out->objective = 0.0;
    for (int i = 0; i < problem_.num_objective_terms(); ++i) {
      out->objective += problem_.objective_term(i).Evaluate(
          q, derivatives ? trajectory_gradient_.data() : nullptr,
          evaluate_options_);
    }
    if (derivatives) {
      out->curvature.assign(trajectory_gradient_.size() * layout_.dimension(),
                            0.0);
      for (int i = 0; i < problem_.num_objective_terms(); ++i) {
        problem_.objective_term(i).AddCurvature(q, out->curvature.data(),
                                                evaluate_options_);
      }
    }
  }
  // Penalty residuals e = w - t on the ADMM rows.
  const std::vector<double>& w = out->admm_values;
  out->residual.resize(w.size());
  out->penalty = 0.0;
  for (int c = 0; c < num_constraints_; ++c) {
    double sum = 0.0;
    for (int r = admm_->row_begin(c); r < admm_->row_end(c); ++r) {
      out->residual[r] = w[r] - target[r];
      sum += out->residual[r] * out->residual[r];
    }
    out->penalty += 0.5 * rho[c] * sum;
  }
  if (!derivatives) return;
  out->gradient.assign(n, 0.0);
  layout_.GatherVector(trajectory_gradient_.data(), out->gradient.data());
  out->objective_gradient_norm = Norm(out->gradient);
  out->penalty_gradient.assign(n, 0.0);
  for (int c = 0; c < num_constraints_; ++c) {
    admm_->TransposeMultiplyAdd(out->stacked, c, rho[c], out->residual.data(),
                                out->penalty_gradient.data());
  }
  out->penalty_gradient_norm = Norm(out->penalty_gradient);
  for (int i = 0; i < n; ++i) out->gradient[i] += out->penalty_gradient[i];
}

double QStepSolver::GradientTolerance() const {
  return options_.dual_tolerance_abs * std::sqrt(layout_.num_variables()) +
         options_.dual_tolerance_rel *
             std::max(current_.objective_gradient_norm,
                      current_.penalty_gradient_norm);
}

QStepResult QStepSolver::Run(std::span<const double> rho,
                             std::span<const double> target, Trajectory* q) {
  QStepResult result;
  for (size_t g = 0; g < term_weights_.size(); ++g) {
    const int f = jacobian_->term(static_cast<int>(g)).function;
    term_weights_[g] = f < num_constraints_ ? rho[f] : 1.0;
  }
  Evaluate(*q, true, rho, target, &current_);
  if (!std::isfinite(current_.total()) || !AllFinite(current_.gradient) ||
      !AllFinite(current_.curvature) || !AllFinite(current_.stacked.jacobian)) {
    result.numerical_failure = true;
    result.message = "non-finite objective, constraint value or derivative";
    return result;
  }
  for (int it = 0; it < options_.max_inner_iterations; ++it) {
    result.gradient_norm = Norm(current_.gradient);
    if (result.gradient_norm <= GradientTolerance()) {
      result.stationary = true;
      return result;
    }
    if (!Step(rho, target, q, &result)) return result;
    ++result.iterations;
  }
  result.gradient_norm = Norm(current_.gradient);
  result.stationary = result.gradient_norm <= GradientTolerance();
  return result;
}

// One accepted Levenberg-Marquardt step, raising the damping after rejected
// trials.  Returns false when no step was accepted (stalled or failed).
bool QStepSolver::Step(std::span<const double> rho,
                       std::span<const double> target, Trajectory* q,
                       QStepResult* result) {
  const int n = layout_.num_variables();
  normal_->Assemble(*jacobian_, current_.stacked, term_weights_,
                    current_.curvature.data(), layout_);
  double growth = 2.0;
  for (int attempt = 0; attempt <= options_.max_damping_retries; ++attempt) {
    normal_->SetDamping(lambda_, kDiagonalFloor, 0.0);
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
    Evaluate(trial_q_, true, rho, target, &trial_);
    const double actual = current_.total() - trial_.total();
    const bool finite =
        std::isfinite(trial_.total()) && AllFinite(trial_.gradient) &&
        AllFinite(trial_.curvature) && AllFinite(trial_.stacked.jacobian);
    if (finite && predicted > 0.0 && actual > kMinGainRatio * predicted) {
      const double gain = actual / predicted;
      lambda_ = std::max(
          kMinDamping,
          lambda_ * std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * gain - 1.0, 3.0)));
      std::swap(current_, trial_);
      std::swap(*q, trial_q_);
      return true;
    }
    if (predicted <= 0.0 || actual == 0.0) {
      // The model predicts no decrease: the point is stationary to round-off.
      result->stationary = true;
      return false;
    }
    lambda_ = std::min(kMaxDamping, lambda_ * growth);
    growth *= 2.0;
  }
  result->stationary = true;  // no decrease found even with large damping
  return false;
}

}  // namespace vigil::internal

// The safeguarded augmented Lagrangian outer loop (method =
// kAugmentedLagrangian): the Admm class's structure, q-step, projections,
// residuals, polishing and detector with ALGENCAN's outer rules
// (docs/algorithm.md, "Safeguarded augmented Lagrangian").
#include <algorithm>
#include <cmath>

#include "solver/admm.h"
#include "solver/safeguarded_penalty.h"

namespace vigil::internal {
namespace {

// The detector's window in outer iterations: each outer iteration is a
// full inner solve, and a stalled constraint's rho grows tenfold per
// iteration, so a few iterations show what 50 ADMM iterations do.
constexpr int kOuterDetectorWindow = 4;
// Consecutive outer iterations at the acceptable level.
constexpr int kOuterAcceptableIterations = 3;
// An outer iteration that changes the objective by less than this times
// its scale (|f| + G_0 L) has stalled: at the zones' kinks the inner solve
// creeps along a valley with |grad F| far from zero.
constexpr double kObjectiveStall = 1e-6;

// rho = rho_s G_0 / L: the penalty on f of a penalty rho_s on the scaled
// problem (objective f / (G_0 L), lengths / L).  Every penalty option of
// the method (initial_penalty_factor, min_rho, max_rho) is a rho_s.
double PenaltyPerScaled(double gradient_scale, double length_scale) {
  return gradient_scale / length_scale;
}

double InfinityNorm(std::span<const double> v) {
  double m = 0.0;
  for (const double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

// Scales from the initial guess: L and the objective's gradient scale
//   G_0 = max(|grad f(x_0)|_inf, c_bar L)
// (1 / L when both vanish), c_bar the least-squares objective terms' mean
// Gauss-Newton curvature: the gradient f has within a move of L.  The
// gradient alone vanishes where x_0 minimises f (path energy at the
// straight line, |grad f| ~ 1e-16 of round-off), and a G_0 of round-off
// made every penalty, tolerance and bound below vanish with it.  With it
// the penalties, tolerances and multiplier bound are unit-free:
// s_f = 1 / (G_0 L) makes the scaled objective change by O(1) over a move
// of L; rho_0 = clamp(initial_penalty_factor, min_rho, max_rho) G_0 / L
// and the detector's and the growth rule's bound max_rho G_0 / L (see
// PenaltyPerScaled).
void Admm::StartSafeguarded() {
  length_scale_ = LengthScale();
  PointEvaluation start;
  const std::vector<double> rho(num_constraints_, 1.0);
  const std::vector<double> u(constraint_rows(), 0.0);
  q_step_.Evaluate(q_, true, rho, u, &start);
  const double g = std::max(InfinityNorm(start.objective_gradient),
                            ObjectiveCurvatureScale() * length_scale_);
  gradient_scale_ = std::isfinite(g) && g > 0.0 ? g : 1.0 / length_scale_;
  const double per_scaled = PenaltyPerScaled(gradient_scale_, length_scale_);
  starting_rho_ = std::clamp(options_.initial_penalty_factor, options_.min_rho,
                             options_.max_rho) *
                  per_scaled;
  detector_ = InfeasibilityDetector(
      std::min(options_.infeasibility_window, kOuterDetectorWindow),
      options_.infeasibility_threshold, true, options_.max_rho * per_scaled);
  previous_infeasibility_.clear();
  scaled_tolerances_ = options_;
  scaled_tolerances_.callbacks.clear();
  scaled_tolerances_.primal_tolerance_abs *= length_scale_;
  scaled_tolerances_.dual_tolerance_abs *= gradient_scale_;
}

// eps_final = dual_tolerance_abs sqrt(n) G_0 + dual_tolerance_rel
// max(|grad f|, |grad P|) at the current point: the q-step's test with its
// absolute part on the scaled gradient.
double Admm::FinalGradientTolerance() const {
  const PointEvaluation& current = q_step_.current();
  return options_.dual_tolerance_abs *
             std::sqrt(static_cast<double>(layout_.num_variables())) *
             gradient_scale_ +
         options_.dual_tolerance_rel * std::max(current.objective_gradient_norm,
                                                current.penalty_gradient_norm);
}

Admm::Next Admm::IterateSafeguarded(int k) {
  const double n = static_cast<double>(layout_.num_variables());
  const double initial =
      options_.initial_inner_tolerance * gradient_scale_ * std::sqrt(n);
  QStepLimits limits;
  limits.max_iterations = options_.max_outer_inner_iterations;
  limits.gradient_tolerance = InnerTolerance(
      k, initial, options_.inner_tolerance_shrink,
      q_step_.current().objective_gradient_norm > 0.0
          ? FinalGradientTolerance()
          : options_.dual_tolerance_abs * std::sqrt(n) * gradient_scale_);
  const QStepResult step = RunQStep(&limits);
  if (AcceptStep(k, step) == Next::kStop) return Next::kStop;
  UpdateDuals();  // u = w + u - P(w + u): the first-order multiplier update
  SafeguardMultipliers(row_offsets_, rho_,
                       options_.multiplier_bound * gradient_scale_, u_);
  {
    ScopedTimer timer(&times_.residuals);
    residuals_.Compute(*rows_, q_step_.current().stacked,
                       q_step_.current().admm_values, layout_.num_variables(),
                       z_, z_prev_, u_, rho_, scaled_tolerances_);
  }
  if (!VerifyIterateUnlessStopped()) {
    FinishStopped();
    return Next::kStop;
  }
  RecordIteration(k);
  if (Diverged(k)) return Next::kStop;
  if (CheckSafeguardedConvergence(step) == Next::kStop) return Next::kStop;
  if (CheckStops(k,
                 "the constraints listed stay violated while their penalties "
                 "grow and their multipliers' pulls cancel") == Next::kStop) {
    return Next::kStop;
  }
  PenaltyGrowthRule rule;
  rule.growth = options_.penalty_growth;
  rule.decrease = options_.infeasibility_decrease;
  rule.max_rho =
      options_.max_rho * PenaltyPerScaled(gradient_scale_, length_scale_);
  rule.feasibility_tolerance = options_.feasibility_tolerance;
  {
    ScopedTimer timer(&times_.penalty);
    GrowPenalties(rule, residuals_.constraints(), ConstraintViolations(),
                  row_offsets_, &previous_infeasibility_, &rho_, &u_);
  }
  RefreshTerms();
  return Next::kContinue;
}

// Converged: every constraint's infeasibility V_c within its tolerance and
// the augmented Lagrangian's gradient (the Lagrangian's, at the updated
// multipliers) within eps_final; or both within acceptable_residual_factor
// times that for kOuterAcceptableIterations outer iterations.
Admm::Next Admm::CheckSafeguardedConvergence(const QStepResult& step) {
  const double tolerance = FinalGradientTolerance();
  // No decrease at all from the inner solve's start (the q-step's damping
  // range exhausted): a minimum of F at a kink of the penalty (a union's
  // distance is flat inside its set), where |grad F| does not vanish.
  const bool stalled = step.iterations == 0 && step.tolerance_met;
  const bool strict = residuals_.PrimalConverged() &&
                      (stalled || step.gradient_norm <= tolerance);
  const double factor = options_.acceptable_residual_factor;
  const double objective = q_step_.current().objective;
  const bool objective_stalled =
      summary_.iterations > 1 &&
      std::abs(objective - previous_objective_) <=
          kObjectiveStall *
              (std::abs(objective) + gradient_scale_ * length_scale_);
  previous_objective_ = objective;
  acceptable_count_ = residuals_.PrimalConverged(factor) &&
                              (stalled || objective_stalled ||
                               step.gradient_norm <= factor * tolerance)
                          ? acceptable_count_ + 1
                          : 0;
  const bool acceptable =
      options_.acceptable_iterations > 0 &&
      acceptable_count_ >=
          std::min(options_.acceptable_iterations, kOuterAcceptableIterations);
  if (!strict && !acceptable) return Next::kContinue;
  return AcceptOrPolish(
      strict, strict ? "infeasibility and stationarity within tolerance"
                     : "infeasibility and stationarity within " +
                           std::to_string(factor) +
                           " x tolerance (acceptable level)");
}

}  // namespace vigil::internal

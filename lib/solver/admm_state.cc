// The solver state of an Admm solve: what a warm start restores and what
// the solve leaves for the next (SolverState, vigil/solver_state.h).
//
// Carried, so that N + M iterations from a state equal N + M in one solve:
// the iterate (the last q-step's end point, not the returned trajectory,
// which may be the best feasible or a polished one), the iteration count
// (the penalty rule's checks, the inner-tolerance schedule and the polish
// retry interval follow it), the starting penalty rho_0, the Levenberg-
// Marquardt damping, the penalty rule's last residuals, the acceptable-
// level count, the polish bookkeeping, the histories, the infeasibility
// detector's window, the iterate guard (best feasible iterate, divergence
// count) and, for the augmented Lagrangian, its scales, last
// infeasibilities and objective, and the last q-step's gradient norms.
#include <algorithm>

#include "solver/admm.h"
#include "solver/state_layout.h"

namespace vigil::internal {
namespace {

constexpr char kAdmm[] = "admm/";

}  // namespace

// z, u and rho when the state describes the problem; summary_ says what
// became of the state.
void Admm::RestoreDuals() {
  if (state_ == nullptr || state_->empty()) return;
  const size_t m = static_cast<size_t>(constraint_rows());
  std::string why = LayoutMismatch(state_->layout, problem_);
  if (why.empty() &&
      (state_->z.size() != m || state_->u.size() != m ||
       state_->rho.size() != static_cast<size_t>(num_constraints_))) {
    why = "its z, u and rho do not have its layout's sizes";
  }
  if (why.empty() && !(AllFinite(state_->z) && AllFinite(state_->u) &&
                       AllFinite(state_->rho))) {
    why = "it has non-finite values";
  }
  if (!why.empty()) {
    summary_.warm_start_status = WarmStartStatus::kIgnored;
    summary_.warm_start = "ignored: " + why;
    return;
  }
  z_ = state_->z;
  u_ = state_->u;
  rho_ = state_->rho;
  summary_.warm_start = "used";
  resume_ = CarryReader(state_->carry, kAdmm).Has("iteration");
  summary_.warm_start_status = WarmStartStatus::kResumed;
  if (!resume_) UseDualsOnly();
}

// A resumed solve keeps its penalties as they were (the augmented
// Lagrangian's live on the scaled objective); duals alone are clamped to
// the options' range.
void Admm::UseDualsOnly() {
  resume_ = false;
  summary_.warm_start_status = WarmStartStatus::kDualsOnly;
  for (double& r : rho_) r = std::clamp(r, options_.min_rho, options_.max_rho);
}

// Everything else; false (nothing changed) when the carry lacks some of it
// or was written by the other method.
bool Admm::RestoreCarry(const Carry& carry) {
  CarryReader in(carry, kAdmm);
  int method = -1, iteration = 0, acceptable = 0, last_polish = 0;
  bool polish_failed = false;
  double starting_rho = 0.0, damping = 0.0;
  double objective_gradient_norm = 0.0, penalty_gradient_norm = 0.0;
  std::vector<double> previous_primal;
  double previous_total_primal = 0.0;
  SolverSummary histories;
  in.Get("method", &method);
  in.Get("iteration", &iteration);
  in.Get("acceptable_count", &acceptable);
  in.Get("last_polish_iteration", &last_polish);
  in.Get("polish_failed", &polish_failed);
  in.Get("starting_rho", &starting_rho);
  in.Get("damping", &damping);
  in.Get("objective_gradient_norm", &objective_gradient_norm);
  in.Get("penalty_gradient_norm", &penalty_gradient_norm);
  in.GetVector("penalty/previous_primal", &previous_primal);
  in.Get("penalty/previous_total_primal", &previous_total_primal);
  in.GetVector("history/objective", &histories.objective_history, iteration);
  in.GetVector("history/primal", &histories.primal_residual_history, iteration);
  in.GetVector("history/dual", &histories.dual_residual_history, iteration);
  in.GetVector("history/rho", &histories.rho_history, iteration);
  in.GetVector("history/violation", &histories.violation_history, iteration);
  const bool safeguarded =
      options_.method == SolverMethod::kAugmentedLagrangian;
  double gradient_scale = gradient_scale_, length_scale = length_scale_;
  double previous_objective = 0.0;
  std::vector<double> previous_infeasibility;
  if (safeguarded) {
    in.Get("gradient_scale", &gradient_scale);
    in.Get("length_scale", &length_scale);
    in.Get("previous_objective", &previous_objective);
    in.GetVector("previous_infeasibility", &previous_infeasibility);
  }
  InfeasibilityDetector detector = detector_;
  IterateGuard guard = guard_;
  if (!in.ok() || method != static_cast<int>(options_.method) ||
      !detector.Restore(CarryReader(carry, "detector/")) ||
      !guard.Restore(CarryReader(carry, "guard/"), q_)) {
    return false;
  }
  first_iteration_ = iteration;
  acceptable_count_ = acceptable;
  last_polish_iteration_ = last_polish;
  polish_failed_ = polish_failed;
  starting_rho_ = starting_rho;
  q_step_.set_damping(damping);
  q_step_.RestoreGradientNorms(objective_gradient_norm, penalty_gradient_norm);
  penalty_.Restore(std::move(previous_primal), previous_total_primal);
  summary_.objective_history = std::move(histories.objective_history);
  summary_.primal_residual_history =
      std::move(histories.primal_residual_history);
  summary_.dual_residual_history = std::move(histories.dual_residual_history);
  summary_.rho_history = std::move(histories.rho_history);
  summary_.violation_history = std::move(histories.violation_history);
  detector_ = std::move(detector);
  guard_ = std::move(guard);
  if (safeguarded) {
    gradient_scale_ = gradient_scale;
    length_scale_ = length_scale;
    previous_objective_ = previous_objective;
    previous_infeasibility_ = std::move(previous_infeasibility);
    // As StartSafeguarded derives them from the scales.
    scaled_tolerances_.primal_tolerance_abs =
        options_.primal_tolerance_abs * length_scale_;
    scaled_tolerances_.dual_tolerance_abs =
        options_.dual_tolerance_abs * gradient_scale_;
  }
  return true;
}

void Admm::SaveState(SolverState* state) const {
  state->layout = StateLayoutOf(problem_, appended_from_);
  state->z = z_;
  state->u = u_;
  state->rho = rho_;
  state->carry.clear();
  CarryWriter out(&state->carry, kAdmm);
  out.Put("method", static_cast<int>(options_.method));
  out.Put("iteration", summary_.iterations);
  out.PutVector("iterate", last_finite_.data());
  out.Put("acceptable_count", acceptable_count_);
  out.Put("last_polish_iteration", last_polish_iteration_);
  out.Put("polish_failed", polish_failed_);
  out.Put("starting_rho", starting_rho_);
  out.Put("damping", q_step_.damping());
  out.Put("objective_gradient_norm", q_step_.current().objective_gradient_norm);
  out.Put("penalty_gradient_norm", q_step_.current().penalty_gradient_norm);
  out.PutVector("penalty/previous_primal", penalty_.previous_primal());
  out.Put("penalty/previous_total_primal", penalty_.previous_total_primal());
  out.PutVector("history/objective", summary_.objective_history);
  out.PutVector("history/primal", summary_.primal_residual_history);
  out.PutVector("history/dual", summary_.dual_residual_history);
  out.PutVector("history/rho", summary_.rho_history);
  out.PutVector("history/violation", summary_.violation_history);
  if (options_.method == SolverMethod::kAugmentedLagrangian) {
    out.Put("gradient_scale", gradient_scale_);
    out.Put("length_scale", length_scale_);
    out.Put("previous_objective", previous_objective_);
    out.PutVector("previous_infeasibility", previous_infeasibility_);
  }
  detector_.Save(CarryWriter(&state->carry, "detector/"));
  guard_.Save(CarryWriter(&state->carry, "guard/"));
}

}  // namespace vigil::internal

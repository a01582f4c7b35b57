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
#include <utility>

#include "solver/admm.h"
#include "solver/admm_carry.h"
#include "solver/state_layout.h"

namespace vigil::internal {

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
  resume_ = CarryReader(state_->carry, AdmmCarry::kPrefix).Has("iteration");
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

// As Run() reaches it: the method's own rule (the augmented Lagrangian's
// on its scaled objective), at the start.
double Admm::StartingPenalty() {
  problem_.ApplyFixedPositions(&q_);
  if (!jacobian_) BuildStructure(/*may_stop=*/false);
  if (options_.method == SolverMethod::kAugmentedLagrangian) {
    StartSafeguarded();
  }
  return StartingRho();
}

// Everything else; false (nothing changed) when the carry lacks some of it
// or was written by the other method.
bool Admm::RestoreCarry(const Carry& carry) {
  AdmmCarry carried;
  InfeasibilityDetector detector = detector_;
  IterateGuard guard = guard_;
  if (!carried.Restore(CarryReader(carry, AdmmCarry::kPrefix)) ||
      carried.method != static_cast<int>(options_.method) ||
      !detector.Restore(CarryReader(carry, "detector/")) ||
      !guard.Restore(CarryReader(carry, "guard/"), q_)) {
    return false;
  }
  Resume(std::move(carried));
  detector_ = std::move(detector);
  guard_ = std::move(guard);
  return true;
}

// Where each carried quantity lives in the solve.  The iterate is the
// solve's start, which the caller took from the state (Solver).
AdmmCarry Admm::Carried() const {
  AdmmCarry c;
  c.method = static_cast<int>(options_.method);
  c.iteration = summary_.iterations;
  c.iterate = last_finite_.data();
  c.acceptable_count = acceptable_count_;
  c.last_polish_iteration = last_polish_iteration_;
  c.polish_failed = polish_failed_;
  c.starting_rho = starting_rho_;
  c.damping = q_step_.damping();
  c.objective_gradient_norm = q_step_.current().objective_gradient_norm;
  c.penalty_gradient_norm = q_step_.current().penalty_gradient_norm;
  c.previous_primal = penalty_.previous_primal();
  c.previous_total_primal = penalty_.previous_total_primal();
  c.objective_history = summary_.objective_history;
  c.primal_history = summary_.primal_residual_history;
  c.dual_history = summary_.dual_residual_history;
  c.rho_history = summary_.rho_history;
  c.violation_history = summary_.violation_history;
  c.gradient_scale = gradient_scale_;
  c.length_scale = length_scale_;
  c.previous_objective = previous_objective_;
  c.previous_infeasibility = previous_infeasibility_;
  return c;
}

void Admm::Resume(AdmmCarry c) {
  first_iteration_ = c.iteration;
  acceptable_count_ = c.acceptable_count;
  last_polish_iteration_ = c.last_polish_iteration;
  polish_failed_ = c.polish_failed;
  starting_rho_ = c.starting_rho;
  q_step_.set_damping(c.damping);
  q_step_.RestoreGradientNorms(c.objective_gradient_norm,
                               c.penalty_gradient_norm);
  penalty_.Restore(std::move(c.previous_primal), c.previous_total_primal);
  summary_.objective_history = std::move(c.objective_history);
  summary_.primal_residual_history = std::move(c.primal_history);
  summary_.dual_residual_history = std::move(c.dual_history);
  summary_.rho_history = std::move(c.rho_history);
  summary_.violation_history = std::move(c.violation_history);
  if (!c.safeguarded()) return;
  gradient_scale_ = c.gradient_scale;
  length_scale_ = c.length_scale;
  previous_objective_ = c.previous_objective;
  previous_infeasibility_ = std::move(c.previous_infeasibility);
  // As StartSafeguarded derives them from the scales.
  scaled_tolerances_.primal_tolerance_abs =
      options_.primal_tolerance_abs * length_scale_;
  scaled_tolerances_.dual_tolerance_abs =
      options_.dual_tolerance_abs * gradient_scale_;
}

void Admm::SaveState(SolverState* state) const {
  state->layout = StateLayoutOf(problem_, appended_from_);
  state->z = z_;
  state->u = u_;
  state->rho = rho_;
  state->carry.clear();
  Carried().Save(CarryWriter(&state->carry, AdmmCarry::kPrefix));
  detector_.Save(CarryWriter(&state->carry, "detector/"));
  guard_.Save(CarryWriter(&state->carry, "guard/"));
}

}  // namespace vigil::internal

// SolverOptions::Validate and ToString(SolverStatus).
#include <cmath>
#include <sstream>
#include <string>

#include "vigil/solver.h"

namespace vigil {
namespace {

// Appends "field = value: rule" when `ok` is false and nothing failed yet.
class Checker {
 public:
  template <class T>
  void Require(bool ok, const char* field, T value, const char* rule) {
    if (ok || !message_.empty()) return;
    std::ostringstream out;
    out << field << " = " << value << ": " << rule;
    message_ = out.str();
  }
  const std::string& message() const { return message_; }

 private:
  std::string message_;
};

bool Positive(double x) { return std::isfinite(x) && x > 0.0; }
bool NonNegative(double x) { return std::isfinite(x) && x >= 0.0; }

}  // namespace

const char* ToString(SolverStatus status) {
  switch (status) {
    case SolverStatus::kConverged:
      return "CONVERGED";
    case SolverStatus::kInfeasible:
      return "INFEASIBLE";
    case SolverStatus::kMaxIterations:
      return "MAX_ITERATIONS";
    case SolverStatus::kTimeLimit:
      return "TIME_LIMIT";
    case SolverStatus::kUserStop:
      return "USER_STOP";
    case SolverStatus::kNumericalFailure:
      return "NUMERICAL_FAILURE";
    case SolverStatus::kInvalidInput:
      return "INVALID_INPUT";
    case SolverStatus::kMemoryLimit:
      return "MEMORY_LIMIT";
    case SolverStatus::kDiverged:
      return "DIVERGED";
  }
  return "UNKNOWN";
}

const char* ToString(SolverMethod method) {
  switch (method) {
    case SolverMethod::kAdmm:
      return "admm";
    case SolverMethod::kAugmentedLagrangian:
      return "augmented_lagrangian";
  }
  return "unknown";
}

std::string SolverOptions::Validate() const {
  Checker c;
  c.Require(max_iterations >= 1, "max_iterations", max_iterations,
            "must be >= 1");
  c.Require(!std::isnan(time_limit_seconds) && time_limit_seconds > 0.0,
            "time_limit_seconds", time_limit_seconds, "must be > 0");
  c.Require(max_inner_iterations >= 1, "max_inner_iterations",
            max_inner_iterations, "must be >= 1");
  c.Require(Positive(initial_rho), "initial_rho", initial_rho,
            "must be finite and > 0");
  c.Require(NonNegative(proximal_weight), "proximal_weight", proximal_weight,
            "must be finite and >= 0");
  c.Require(std::isfinite(rho_mu) && rho_mu > 1.0, "rho_mu", rho_mu,
            "must be finite and > 1");
  c.Require(std::isfinite(rho_tau) && rho_tau > 1.0, "rho_tau", rho_tau,
            "must be finite and > 1");
  c.Require(rho_update_interval >= 1, "rho_update_interval",
            rho_update_interval, "must be >= 1");
  c.Require(Positive(min_rho), "min_rho", min_rho, "must be finite and > 0");
  c.Require(Positive(max_rho) && max_rho >= min_rho, "max_rho", max_rho,
            "must be finite and >= min_rho");
  c.Require(initial_rho >= min_rho && initial_rho <= max_rho, "initial_rho",
            initial_rho, "must lie in [min_rho, max_rho]");
  c.Require(NonNegative(primal_tolerance_abs), "primal_tolerance_abs",
            primal_tolerance_abs, "must be finite and >= 0");
  c.Require(NonNegative(primal_tolerance_rel), "primal_tolerance_rel",
            primal_tolerance_rel, "must be finite and >= 0");
  c.Require(primal_tolerance_abs > 0.0 || primal_tolerance_rel > 0.0,
            "primal_tolerance_abs", primal_tolerance_abs,
            "the absolute or the relative primal tolerance must be > 0");
  c.Require(NonNegative(dual_tolerance_abs), "dual_tolerance_abs",
            dual_tolerance_abs, "must be finite and >= 0");
  c.Require(NonNegative(dual_tolerance_rel), "dual_tolerance_rel",
            dual_tolerance_rel, "must be finite and >= 0");
  c.Require(dual_tolerance_abs > 0.0 || dual_tolerance_rel > 0.0,
            "dual_tolerance_abs", dual_tolerance_abs,
            "the absolute or the relative dual tolerance must be > 0");
  c.Require(Positive(feasibility_tolerance), "feasibility_tolerance",
            feasibility_tolerance, "must be finite and > 0");
  c.Require(std::isfinite(acceptable_residual_factor) &&
                acceptable_residual_factor >= 1.0,
            "acceptable_residual_factor", acceptable_residual_factor,
            "must be finite and >= 1");
  c.Require(acceptable_iterations >= 0, "acceptable_iterations",
            acceptable_iterations, "must be >= 0");
  c.Require(method == SolverMethod::kAdmm ||
                method == SolverMethod::kAugmentedLagrangian,
            "method", static_cast<int>(method), "unknown method");
  c.Require(Positive(initial_penalty_factor), "initial_penalty_factor",
            initial_penalty_factor, "must be finite and > 0");
  c.Require(Positive(initial_inner_tolerance), "initial_inner_tolerance",
            initial_inner_tolerance, "must be finite and > 0");
  c.Require(Positive(inner_tolerance_shrink) && inner_tolerance_shrink <= 1.0,
            "inner_tolerance_shrink", inner_tolerance_shrink,
            "must lie in (0, 1]");
  c.Require(std::isfinite(penalty_growth) && penalty_growth > 1.0,
            "penalty_growth", penalty_growth, "must be finite and > 1");
  c.Require(Positive(infeasibility_decrease) && infeasibility_decrease < 1.0,
            "infeasibility_decrease", infeasibility_decrease,
            "must lie in (0, 1)");
  c.Require(Positive(multiplier_bound), "multiplier_bound", multiplier_bound,
            "must be finite and > 0");
  c.Require(max_outer_inner_iterations >= 1, "max_outer_inner_iterations",
            max_outer_inner_iterations, "must be >= 1");
  c.Require(NonNegative(divergence_factor) &&
                (divergence_factor == 0.0 || divergence_factor > 1.0),
            "divergence_factor", divergence_factor,
            "must be 0 (off) or finite and > 1");
  c.Require(divergence_iterations >= 1, "divergence_iterations",
            divergence_iterations, "must be >= 1");
  c.Require(NonNegative(polish_margin), "polish_margin", polish_margin,
            "must be finite and >= 0");
  c.Require(max_polish_iterations >= 1, "max_polish_iterations",
            max_polish_iterations, "must be >= 1");
  c.Require(infeasibility_window >= 2, "infeasibility_window",
            infeasibility_window, "must be >= 2");
  c.Require(Positive(infeasibility_threshold), "infeasibility_threshold",
            infeasibility_threshold, "must be finite and > 0");
  c.Require(Positive(initial_damping), "initial_damping", initial_damping,
            "must be finite and > 0");
  c.Require(max_damping_retries >= 0, "max_damping_retries",
            max_damping_retries, "must be >= 0");
  c.Require(quasi_newton_memory >= 0, "quasi_newton_memory",
            quasi_newton_memory, "must be >= 0 (0 = off)");
  c.Require(max_inner_evaluations == 0 || max_inner_evaluations >= 3,
            "max_inner_evaluations", max_inner_evaluations,
            "must be 0 (no limit) or >= 3 (start, curvature and one trial)");
  c.Require(NonNegative(max_memory_bytes), "max_memory_bytes", max_memory_bytes,
            "must be finite and >= 0 (0 = no limit)");
  c.Require(num_threads >= 1, "num_threads", num_threads, "must be >= 1");
  for (size_t i = 0; i < callbacks.size(); ++i) {
    const std::string field =
        std::string("callbacks[").append(std::to_string(i)).append("]");
    c.Require(static_cast<bool>(callbacks[i]), field.c_str(), "empty",
              "must not be empty");
  }
  return c.message();
}

}  // namespace vigil

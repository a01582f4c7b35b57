// SolverSummary's reports.
#include <cstdio>
#include <string>
#include <utility>

#include "vigil/solver.h"

namespace vigil {
namespace {

std::string Format(const char* format, auto... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), format, args...);
  return buffer;
}

// The method's name in the reports' titles.
const char* Label(SolverMethod method) {
  return method == SolverMethod::kAdmm ? "ADMM" : "augmented Lagrangian";
}

}  // namespace

double SolverSummary::TimedSeconds() const {
  return objective_seconds + jacobian_seconds + normal_assembly_seconds +
         factorization_seconds + projection_seconds + q_step_seconds +
         setup_seconds + presolve_seconds + analysis_seconds +
         dual_update_seconds + residual_seconds + verifier_seconds +
         penalty_seconds + terms_seconds + callback_seconds + polish_seconds +
         finish_seconds;
}

bool SolverSummary::IsSolutionUsable() const {
  return status != SolverStatus::kInvalidInput &&
         status != SolverStatus::kMemoryLimit;
}

std::string SolverSummary::BriefReport() const {
  return Format(
      "Vigil %s: %s, %d iterations, objective %.6g -> %.6g, worst "
      "violation %.3g m, %.3f s",
      Label(method), ToString(status), iterations, initial_objective,
      final_objective, worst_violation, total_seconds);
}

std::string SolverSummary::FullReport() const {
  std::string out = Format("\nSolver Summary (Vigil %s)\n\n", Label(method));
  out += Format("%-28s%16s\n", "", "value");
  out += Format("%-28s%16d\n", "Free variables", num_variables);
  out += Format("%-28s%16d\n", "Constraints", num_constraints);
  out += Format("%-28s%16d\n", "Constraint rows", num_constraint_rows);
  out += Format("%-28s%16d\n", "Terms", num_terms);
  out += Format("%-28s%16d\n", "Jacobian non-zeros", jacobian_nonzeros);
  out += Format("%-28s%16d\n", "Normal matrix non-zeros", normal_nonzeros);
  out += "\n";
  out += Format(
      "%-28s%16d\n",
      method == SolverMethod::kAdmm ? "ADMM iterations" : "Outer iterations",
      iterations);
  out += Format("%-28s%16d\n", "Inner (LM) steps", inner_iterations);
  out += Format("%-28s%16d\n", "Factorizations", num_factorizations);
  out += Format("%-28s%16d\n", "Objective evaluations", objective_evaluations);
  out += Format("%-28s%16d\n", "  most in one iteration",
                max_iteration_objective_evaluations);
  out += Format("%-28s%16d\n", "Symbolic analyses", num_analyses);
  out += Format("%-28s%16d\n", "Presolve: excluded terms",
                presolve_excluded_terms);
  out += Format("%-28s%16s\n", "Warm start",
                warm_start.empty() ? "no" : warm_start.substr(0, 16).c_str());
  out += Format("%-28s%16d\n", "Initial detours", initial_detours);
  out += "\n";
  out += Format("%-28s%16.6e\n", "Initial objective", initial_objective);
  out += Format("%-28s%16.6e\n", "Final objective", final_objective);
  out += Format("%-28s%16.6e\n", "Primal residual", final_primal_residual);
  out += Format("%-28s%16.6e\n", "Dual residual", final_dual_residual);
  out += Format("%-28s%16.6e\n", "Worst violation (m)", worst_violation);
  out += Format("%-28s%16s\n", "Acceptable level",
                acceptable_level ? "yes" : "no");
  out += "\n";
  out += Format("%-28s%16s\n", "Polish",
                !polish_ran        ? "not run"
                : polish_succeeded ? "succeeded"
                                   : "failed");
  if (polish_ran) {
    out += Format("%-28s%16d\n", "  iterations", polish_iterations);
    out +=
        Format("%-28s%16.6e\n", "  objective change", polish_objective_change);
    out += Format("%-28s%16.6e\n", "  max displacement (m)",
                  polish_max_displacement);
  }
  out += "\nTime (in seconds, wall):\n";
  const std::pair<const char*, double> phases[] = {
      {"  Set-up", setup_seconds},
      {"  Presolve", presolve_seconds},
      {"  Analysis", analysis_seconds},
      {"  Objective", objective_seconds},
      {"  Jacobian", jacobian_seconds},
      {"  Normal assembly", normal_assembly_seconds},
      {"  Factorization", factorization_seconds},
      {"  Projection", projection_seconds},
      {"  Q-step other", q_step_seconds},
      {"  Dual update", dual_update_seconds},
      {"  Residuals", residual_seconds},
      {"  Verifier", verifier_seconds},
      {"  Penalty, detector", penalty_seconds},
      {"  New terms", terms_seconds},
      {"  Callbacks", callback_seconds},
      {"  Polish", polish_seconds},
      {"  Finish", finish_seconds},
      {"  Untimed", total_seconds - TimedSeconds()}};
  for (const auto& [name, seconds] : phases) {
    out += Format("%-28s%16.6f\n", name, seconds);
  }
  out += Format("%-28s%16.6f\n", "Total", total_seconds);
  if (!constraints.empty()) {
    out += "\n";
    out += Format("%-24s %-11s %12s %12s %12s %12s\n", "constraint", "type",
                  "violation", "primal", "dual growth", "rho");
    for (const ConstraintReport& c : constraints) {
      out += Format("%-24s %-11s %12.4e %12.4e %12.4e %12.4e\n",
                    c.name.substr(0, 24).c_str(), c.type.substr(0, 11).c_str(),
                    c.violation, c.primal_residual, c.dual_growth, c.rho);
    }
    for (const ConstraintReport& c : constraints) {
      if (!c.presolve_note.empty())
        out += "Presolve: " + c.presolve_note + "\n";
    }
  }
  if (!infeasible_constraints.empty()) {
    out += "\nConstraints at fault:";
    for (const std::string& name : infeasible_constraints) out += " " + name;
    out += "\n";
  }
  out += Format("\nTermination: %s", ToString(status));
  out += " (" + message + ")\n";
  return out;
}

}  // namespace vigil

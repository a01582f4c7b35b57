// The ADMM planner (paper section IV): options, summary and Solve().
#ifndef VIGIL_SOLVER_H_
#define VIGIL_SOLVER_H_

#include <functional>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "vigil/problem.h"
#include "vigil/trajectory.h"

namespace vigil {

enum class SolverStatus {
  kConverged,         // residuals small AND the trajectory itself feasible
  kInfeasible,        // duals grow linearly: constraints at fault listed
  kMaxIterations,
  kTimeLimit,
  kUserStop,          // a callback (or a signal handler) asked to stop
  kNumericalFailure,  // non-finite values; the last finite iterate is kept
  kInvalidInput,      // options or problem failed validation
};
const char* ToString(SolverStatus status);

// What an iteration callback sees.
struct IterationSummary {
  int iteration = 0;
  double objective = 0.0;        // sum of objective-term costs
  double primal_residual = 0.0;  // |D(q) - z|
  double dual_residual = 0.0;    // |rho J^T (z - z_prev)|
  double rho = 0.0;              // geometric mean of block penalties
  double worst_violation = 0.0;  // verifier, metres
  double seconds = 0.0;          // since the solve started
  const Trajectory* trajectory = nullptr;  // the current iterate
};

enum class CallbackResult { kContinue, kStop };
using IterationCallback =
    std::function<CallbackResult(const IterationSummary& summary)>;

struct SolverOptions {
  // Outer (ADMM) iterations and limits.
  int max_iterations = 500;
  double time_limit_seconds = std::numeric_limits<double>::infinity();
  // Inner Levenberg-Marquardt iterations per q-step (inexact q-step).
  int max_inner_iterations = 5;

  // Penalty.  rho_c starts at initial_rho for every constraint block c.
  double initial_rho = 1.0;
  bool adaptive_rho = true;
  double rho_mu = 2.0;   // residual ratio that triggers a change (paper)
  double rho_tau = 1.4;  // factor of each change (paper)
  double min_rho = 1e-6;
  double max_rho = 1e8;
  bool per_constraint_rho = true;  // adapt each constraint's rho on its own

  // Stopping.
  double primal_tolerance_abs = 1e-6;
  double primal_tolerance_rel = 1e-4;
  double dual_tolerance_abs = 1e-6;
  double dual_tolerance_rel = 1e-4;
  double feasibility_tolerance = 1e-6;  // metres, on the trajectory itself

  // Polishing: project onto violated and active constraints at the end.
  bool polish = true;

  // Infeasibility detection on u^k / k over a window of iterations.
  bool detect_infeasibility = true;
  int infeasibility_window = 50;
  double infeasibility_threshold = 1e-3;

  // Levenberg-Marquardt.
  double initial_damping = 1e-4;
  int max_damping_retries = 10;

  int num_threads = 1;

  // Per-iteration progress table; null = silent.
  std::ostream* log = nullptr;
  std::vector<IterationCallback> callbacks;

  // Empty when valid; else "field = value: rule".
  std::string Validate() const;
};

struct ConstraintReport {
  std::string name, type;
  double violation = 0.0;  // verifier, metres
  double dual_growth = 0.0;  // |u^k / k| over the detection window
  double rho = 0.0;
};

struct SolverSummary {
  SolverStatus status = SolverStatus::kInvalidInput;
  std::string message;
  int iterations = 0;
  double initial_objective = 0.0, final_objective = 0.0;
  double worst_violation = 0.0;  // from the verifier, on the result
  std::vector<ConstraintReport> constraints;
  std::vector<std::string> infeasible_constraints;  // names, when infeasible

  // Histories, one entry per ADMM iteration.
  std::vector<double> objective_history, primal_residual_history,
      dual_residual_history, rho_history, violation_history;

  // Polishing.
  bool polish_ran = false;
  double polish_objective_change = 0.0;
  double polish_max_displacement = 0.0;

  // Time per phase, seconds.
  double total_seconds = 0.0, objective_seconds = 0.0,
         jacobian_seconds = 0.0, factorization_seconds = 0.0,
         projection_seconds = 0.0, analysis_seconds = 0.0;
  int num_factorizations = 0, num_analyses = 0;

  bool IsSolutionUsable() const;
  std::string BriefReport() const;
  std::string FullReport() const;
};

// The ADMM state, for warm starts: z, u and rho per constraint row/block.
// Filled by Solve(); passed back in, it resumes from where it stopped.
struct SolverState {
  std::vector<double> z, u, rho;
  bool empty() const { return z.empty(); }
};

// Solves `problem` from the initial guess in *trajectory (its fixed
// positions are overwritten with the problem's) and writes the result
// there.  When `state` is not null and not empty, ADMM resumes from it; on
// return it holds the final state.
void Solve(const SolverOptions& options, Problem* problem,
           Trajectory* trajectory, SolverSummary* summary,
           SolverState* state = nullptr);

}  // namespace vigil

#endif  // VIGIL_SOLVER_H_

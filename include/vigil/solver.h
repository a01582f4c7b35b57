// The ADMM planner (paper section IV): options, summary and Solve().
//
//   vigil::SolverOptions options;
//   options.log = &std::cout;
//   vigil::Trajectory q = problem.StraightLine();
//   vigil::SolverSummary summary;
//   vigil::Solve(options, &problem, &q, &summary);
//   std::cout << summary.FullReport();
//
// The exact formulas (q-step, z/u updates, residuals, penalty rule,
// stopping, polishing, infeasibility rule) are in docs/algorithm.md.
#ifndef VIGIL_SOLVER_H_
#define VIGIL_SOLVER_H_

#include <atomic>
#include <functional>
#include <iosfwd>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vigil/problem.h"
#include "vigil/solver_state.h"
#include "vigil/trajectory.h"

namespace vigil {

enum class SolverStatus {
  kConverged,   // residuals small AND the trajectory itself feasible
  kInfeasible,  // duals grow linearly: constraints at fault listed
  kMaxIterations,
  kTimeLimit,
  kUserStop,          // a callback (or a signal handler) asked to stop
  kNumericalFailure,  // non-finite values; the last finite iterate is kept
  kInvalidInput,      // options or problem failed validation
  kMemoryLimit,       // EstimateMemory() exceeds max_memory_bytes; nothing done
  // The iterates left the problem's scale (see divergence_factor); the
  // returned trajectory is the best iterate seen, not the last.
  kDiverged,
};
const char* ToString(SolverStatus status);

// What an iteration callback sees.
struct IterationSummary {
  int iteration = 0;
  double objective = 0.0;                  // sum of objective-term costs
  double primal_residual = 0.0;            // |D(q) - z|
  double dual_residual = 0.0;              // |rho J^T (z - z_prev)|
  double rho = 0.0;                        // geometric mean of block penalties
  double worst_violation = 0.0;            // verifier, metres
  double seconds = 0.0;                    // since the solve started
  const Trajectory* trajectory = nullptr;  // the current iterate
};

// The outer method (docs/algorithm.md).
enum class SolverMethod {
  // The paper's generalised ADMM: one inexact q-step (at most
  // max_inner_iterations Levenberg-Marquardt steps) per iteration, a
  // proximal term, rho raised or lowered by rho_tau.
  kAdmm,
  // A safeguarded augmented Lagrangian (ALGENCAN's rules): each outer
  // iteration minimises the augmented Lagrangian to a tolerance that
  // shrinks with the outer iteration, multipliers are projected onto a
  // bounded box, and a constraint's penalty only grows, when its
  // infeasibility did not fall by infeasibility_decrease.  max_iterations
  // then counts outer iterations.
  kAugmentedLagrangian,
};
const char* ToString(SolverMethod method);

enum class CallbackResult { kContinue, kStop };
using IterationCallback =
    std::function<CallbackResult(const IterationSummary& summary)>;

struct SolverOptions {
  SolverMethod method = SolverMethod::kAdmm;
  // Outer (ADMM) iterations and limits.
  int max_iterations = 500;
  double time_limit_seconds = std::numeric_limits<double>::infinity();
  // Inner Levenberg-Marquardt iterations per q-step (inexact q-step).
  int max_inner_iterations = 5;
  // Proximal weight sigma: each q-step adds sigma/2 |x - x_k|^2 (x_k its
  // starting point), so that early iterates, whose multipliers are still
  // small, do not jump into zones or other basins.  It vanishes at a fixed
  // point, so it does not change the solutions; 0 turns it off.
  double proximal_weight = 0.1;
  // Initial repair (2-D): before ADMM starts, each run of an agent's
  // segments through a forbidden zone is rerouted along the shortest way
  // round it (docs/algorithm.md, "Initial repair"), so that the solve does
  // not start with a path whose halves are pushed out through opposite
  // faces.  Not applied when a warm SolverState is passed.
  bool initial_repair = true;
  // Deprecated name of initial_repair: when set, it overrides it.
  std::optional<bool> route_around_zones;

  // Penalty of the augmented Lagrangian.  rho_c starts at
  // rho_0 = clamp(max(initial_rho / L^2, c_bar), min_rho, max_rho) for
  // every constraint c, L the agents' mean travel bound (problem length
  // unit; 1 when unbounded), c_bar the mean diagonal of J_r^T J_r of the
  // least-squares objective terms at the initial guess (0 without any), so
  // that the objective, not the constraints, shapes the first iterates
  // (continuation).  At every check (every 2 iterations by default, see
  // rho_update_interval) rho_c is multiplied by rho_tau where c's
  // violation did not halve since the last check, and divided by it, down
  // to rho_0, where c is satisfied (docs/algorithm.md, "Penalty").  Paper
  // tests (L = 0.5 m): rho_0 = 1e-3.
  double initial_rho = 2.5e-4;
  bool adaptive_rho = true;
  double rho_tau = 1.4;  // factor of each change (paper)
  // Residual balancing instead of the rule above (Boyd et al. 2011,
  // section 3.4.1, on residuals relative to their tolerances as in OSQP):
  // at each check rho_c *= rho_tau when r_c / eps_pri,c > rho_mu
  // s_c / eps_dual,c, rho_c /= rho_tau (down to rho_0) when s_c /
  // eps_dual,c > rho_mu r_c / eps_pri,c.  Off by default: measured worse
  // on the paper tests (docs/algorithm.md, "Penalty").
  bool residual_balancing = false;
  double rho_mu = 2.0;  // residual balancing's margin (paper)
  double min_rho = 1e-6;
  double max_rho = 1e8;
  bool per_constraint_rho = true;  // adapt each constraint's rho on its own
  // The rule is called at the iterations that are multiples of this and
  // acts at the even ones, i.e. every lcm(2, rho_update_interval)
  // iterations: 1 or 2 -> every 2, 3 -> every 6.
  int rho_update_interval = 1;

  // Stopping (see docs/algorithm.md).  Per constraint c with m_c rows:
  //   |r_c| <= primal_tolerance_abs sqrt(m_c) + primal_tolerance_rel
  //            max(|D_c|, |z_c|)
  // and in total |s| <= dual_tolerance_abs sqrt(n) + dual_tolerance_rel
  // |sum_c rho_c J_c^T u_c|; plus a stationary q-step and the verifier's
  // worst violation <= feasibility_tolerance (after polishing if needed).
  // The ADMM tolerances can stay loose (as OSQP's): polishing makes the
  // trajectory feasible exactly.
  double primal_tolerance_abs = 1e-5;
  double primal_tolerance_rel = 1e-4;
  double dual_tolerance_abs = 1e-5;
  double dual_tolerance_rel = 1e-3;
  double feasibility_tolerance = 1e-6;
  // Acceptable level (as IPOPT's): when the residual tests hold with their
  // tolerances multiplied by acceptable_residual_factor for
  // acceptable_iterations consecutive iterations, ADMM is deemed stalled
  // near a solution (typically oscillating at kinks); the trajectory is
  // polished and, when the verifier accepts it, the solve ends kConverged
  // with summary.acceptable_level set.  acceptable_iterations = 0 disables.
  double acceptable_residual_factor = 30.0;
  int acceptable_iterations = 10;

  // Polishing: once the residuals meet their tolerances but the verifier
  // still sees a violation, move the trajectory the least amount onto the
  // violated and active constraints, ending polish_margin inside them.
  bool polish = true;
  double polish_margin = 1e-5;  // metres (units of D)
  int max_polish_iterations = 30;

  // Safeguarded augmented Lagrangian (method = kAugmentedLagrangian; see
  // docs/algorithm.md, "Safeguarded augmented Lagrangian").  Units: the
  // objective is scaled by s_f = 1 / (G_0 L), G_0 = max(|grad f(x_0)|_inf,
  // L x its least-squares terms' mean curvature) (IPOPT's gradient-based
  // scaling, made exact), lengths by L, the agents' mean travel bound, so
  // none of these depends on the problem's units.  A penalty rho_s on the
  // scaled problem is rho = rho_s G_0 / L.
  //   rho_0 = clamp(initial_penalty_factor, min_rho, max_rho) G_0 / L,
  //           at most max_rho G_0 / L later
  //   inner tolerance eps_k = max(eps_final, initial_inner_tolerance *
  //           inner_tolerance_shrink^(k-1)) (scaled gradient, inf-norm 1
  //           at the start), eps_final from the dual tolerances
  //   a constraint's rho *= penalty_growth when its infeasibility exceeds
  //           its tolerance and infeasibility_decrease times its last value
  //   multipliers clipped to +-multiplier_bound G_0 (at max_rho: scaled
  //           duals, shifts of a row's target, within multiplier_bound /
  //           max_rho L = 4 L)
  // Each outer iteration takes at most max_outer_inner_iterations
  // Levenberg-Marquardt steps.
  double initial_penalty_factor = 10.0;
  double initial_inner_tolerance = 1e-1;
  double inner_tolerance_shrink = 0.1;
  double penalty_growth = 10.0;
  double infeasibility_decrease = 0.5;
  double multiplier_bound = 4e8;
  int max_outer_inner_iterations = 200;

  // Divergence: the solve ends kDiverged when the verifier's worst
  // violation exceeds divergence_factor times the larger of the initial
  // guess's worst violation and L (the agents' mean travel bound) for
  // divergence_iterations consecutive iterations; the best iterate seen
  // is returned.  0 disables.
  double divergence_factor = 10.0;
  int divergence_iterations = 5;

  // Presolve (docs/algorithm.md): before iterating, each union constraint
  // (meeting, waypoint) drops the members (steps, segments) that no
  // trajectory within the travel bounds can satisfy, given the fixed starts
  // and goals; its projection then chooses among the reachable members only.
  // A union with no reachable member ends the solve at once with
  // kInfeasible (0 iterations), naming it.
  bool presolve = true;

  // Infeasibility detection: over each window of iterations, the
  // rho-weighted mean primal residual of each constraint (the growth of its
  // unscaled dual rho u per unit of rho, metres for the built-ins).  When
  // some constraint's figure stays above the threshold while the growing
  // duals cancel each other's pull on the variables (a unit-free test,
  // docs/algorithm.md), the solve stops with kInfeasible naming the
  // constraints whose duals grow.  The first window is not judged.
  bool detect_infeasibility = true;
  int infeasibility_window = 50;
  double infeasibility_threshold = 1e-3;

  // Levenberg-Marquardt (q-step): damping lambda * max(diag(H), 1e-12),
  // raised after a rejected step or a non-positive-definite matrix, at
  // most max_damping_retries times per step.
  double initial_damping = 1e-4;
  int max_damping_retries = 10;
  // Quasi-Newton correction of the q-step's model (docs/q-step.md): the
  // last quasi_newton_memory accepted steps and their objective gradient
  // changes give the model the couplings between positions that the
  // per-position curvature blocks miss (limited-memory BFGS, compact form,
  // solved by Woodbury on the sparse factorisation).  0 turns it off.
  int quasi_newton_memory = 0;
  // The q-step's model of rho/2 dist(v, B)^2 for constraints whose sets are
  // balls centred at 0 (travel bounds, meetings): true adds the exact
  // tangential curvature rho |e| / |v| (I - n n^T) to the normal part, the
  // multipliers' share of the Lagrangian's Hessian, which the normal part
  // alone misses (docs/q-step.md).  Off by default: with the augmented
  // Lagrangian it lowers the small suite's median objective ratio from
  // 1.024 to 1.007 and the inner steps, but one regression case
  // (three-d-separation) then ends INFEASIBLE.
  bool ball_tangential_curvature = false;
  // Objective evaluations per q-step, hence per ADMM iteration: the start
  // point (when not reused), the curvature pass and every trial point.
  // 0 = no limit (max_inner_iterations and max_damping_retries bound them).
  int max_inner_evaluations = 0;

  // Memory limit: when > 0, Solve() first estimates its working set
  // (EstimateMemory in vigil/memory_estimate.h) and, when the estimate is
  // larger, allocates nothing and ends kMemoryLimit with the estimate in
  // the message.  Terms that constraints append during the solve (broad
  // phases) are not foreseen.  0 = no limit.
  double max_memory_bytes = 0.0;

  // Threads for objective evaluation and Jacobian assembly.  Results are
  // bit-identical for any value.
  int num_threads = 1;

  // Per-iteration progress table; null = silent.
  std::ostream* log = nullptr;
  std::vector<IterationCallback> callbacks;
  // When not null and set (by a signal handler, another thread), the solve
  // ends with kUserStop and the current iterate.  It is polled, like
  // time_limit_seconds, between iterations and inside them before every
  // factorisation and trial point, so that a stop waits for at most one of
  // those; a factorisation the symbolic analysis predicts to end past the
  // time limit is not started (kTimeLimit).  Callbacks run only between
  // iterations.
  const std::atomic<bool>* stop_flag = nullptr;

  // Empty when valid; else "field = value: rule".
  std::string Validate() const;
};

// What a solve made of the state it was given.
enum class WarmStartStatus {
  kCold,     // no state given
  kResumed,  // the solve continued the one that wrote the state exactly
  // The state's duals and penalties were used, not its iterate and
  // bookkeeping (a state extended for appended constraints, or one without
  // them); the solve starts from the trajectory given.
  kDualsOnly,
  // The state does not describe the problem (summary.warm_start says how):
  // the solve started from the trajectory given, cold.
  kIgnored,
};
const char* ToString(WarmStartStatus status);

// One constraint at the end of a solve.
struct ConstraintReport {
  std::string name, type;
  double violation = 0.0;        // verifier, metres
  double dual_growth = 0.0;      // detector's figure over its last window
  double rho = 0.0;              // final penalty
  double primal_residual = 0.0;  // |D_c(q) - z_c|
  // Why the presolve excluded members of this constraint, or found none
  // reachable; empty otherwise.
  std::string presolve_note;
};

struct SolverSummary {
  SolverStatus status = SolverStatus::kInvalidInput;
  std::string message;
  // The outer method that ran (the options' method); the reports name it.
  SolverMethod method = SolverMethod::kAdmm;
  // The iteration count at the end; a resumed solve (kResumed) continues
  // the count of the solve that wrote its state, and so do the histories.
  int iterations = 0;
  double initial_objective = 0.0, final_objective = 0.0;
  double worst_violation = 0.0;  // from the verifier, on the result
  std::vector<ConstraintReport> constraints;
  std::vector<std::string> infeasible_constraints;  // names, when infeasible
  // Union members (steps, segments) the presolve found out of reach.
  int presolve_excluded_terms = 0;

  // Histories, one entry per ADMM iteration.
  std::vector<double> objective_history, primal_residual_history,
      dual_residual_history, rho_history, violation_history;

  // Polishing (the last successful run, or the last attempt).
  bool polish_ran = false;        // attempted at least once
  bool polish_succeeded = false;  // the returned trajectory is polished
  int polish_iterations = 0;
  double polish_objective_change = 0.0;  // objective after - before
  double polish_max_displacement = 0.0;  // metres, largest position move

  // The returned trajectory is an earlier verified-feasible iterate with a
  // lower objective than the last one (its iteration), or -1.
  int best_feasible_iteration = -1;
  int inner_iterations = 0;  // accepted Levenberg-Marquardt steps in total
  // Objective evaluations of the q-steps (value and gradient, or curvature),
  // in total and in the ADMM iteration that used the most.
  int objective_evaluations = 0, max_iteration_objective_evaluations = 0;
  bool acceptable_level = false;  // converged at the acceptable level
  // What became of the warm start (see SolverState and Solver::WarmStart).
  WarmStartStatus warm_start_status = WarmStartStatus::kCold;
  std::string warm_start;   // "used", "ignored: why" or "" (cold start)
  int initial_detours = 0;  // runs rerouted by the initial repair

  // Wall time per phase, seconds.  The phases are exclusive (a phase
  // inside another is charged to itself only), so TimedSeconds() is
  // total_seconds less the statements between phases.
  double total_seconds = 0.0;
  // In the q-step: objective (value, gradient, curvature), constraint
  // Jacobian, normal-matrix assembly, factorisation and solve, projection,
  // and the rest of the Levenberg-Marquardt bookkeeping.
  double objective_seconds = 0.0, jacobian_seconds = 0.0,
         normal_assembly_seconds = 0.0, factorization_seconds = 0.0,
         projection_seconds = 0.0, q_step_seconds = 0.0;
  // Around it: set-up (options, initial repair, first terms and duals),
  // presolve, structure and symbolic analyses, z and u updates, residuals,
  // verifier, penalty rule and infeasibility detector, constraints' new
  // terms, the caller's callbacks, polishing and the final summary.
  double setup_seconds = 0.0, presolve_seconds = 0.0, analysis_seconds = 0.0,
         dual_update_seconds = 0.0, residual_seconds = 0.0,
         verifier_seconds = 0.0, penalty_seconds = 0.0, terms_seconds = 0.0,
         callback_seconds = 0.0, polish_seconds = 0.0, finish_seconds = 0.0;
  int num_factorizations = 0, num_analyses = 0;
  // The sum of the phases above.
  double TimedSeconds() const;

  // True when the returned trajectory is a finite iterate of the solver
  // (every status but kInvalidInput; feasible only for kConverged).
  bool IsSolutionUsable() const;
  // One line: status, iterations, objective, worst violation, time.
  std::string BriefReport() const;
  // A table: options in effect are not repeated; problem size, per-phase
  // times, residuals, polishing and per-constraint figures.
  std::string FullReport() const;

  // Sizes, filled by Solve().
  int num_variables = 0, num_constraint_rows = 0, num_constraints = 0;
  int num_terms = 0, jacobian_nonzeros = 0, normal_nonzeros = 0;
  double final_primal_residual = 0.0, final_dual_residual = 0.0;
};

// A solver with a lifecycle, as OSQP's: set up once for a problem, then
// solved any number of times, cold or warm, with options changed and
// constraints appended in between.
//
//   vigil::Solver solver;
//   std::string error = solver.Setup(options, &problem);
//   solver.Solve(&q, &summary);                   // cold, from q
//   vigil::SolverState state = solver.state();
//   solver.WarmStart(q, state);
//   solver.Solve(&q, &summary);                   // resumes
//
// kConverged means the residuals met their tolerances, the q-step was
// stationary and vigil::Verify measured the returned trajectory within
// feasibility_tolerance.
class Solver {
 public:
  Solver();
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  // Validates `options` (SolverOptions::Validate), builds the problem's
  // structure (variables, stacked Jacobian, normal-matrix pattern) and its
  // symbolic analysis, which every solve whose pattern is the same reuses.
  // `problem` must outlive the solver's use of it.  Solving leaves it as it
  // is: the terms a solve appends (Constraint::UpdateTerms) go to the
  // solver's copies of the constraints (Constraint::Clone).  Returns "" or
  // the error (the solver is then not set up, and Solve reports
  // kInvalidInput).
  std::string Setup(const SolverOptions& options, const Problem* problem);

  // The options of the next solves.  What may change: tolerances, limits,
  // penalty and damping parameters, polishing, callbacks, log, stop flag.
  // What may not (the structure or the state's meaning depends on it):
  // method, presolve, num_threads, quasi_newton_memory,
  // infeasibility_window.  Returns "" or why not (options unchanged).
  std::string UpdateOptions(const SolverOptions& options);

  // The next Solve resumes from `state` (e.g. state() of an earlier solve,
  // or a plan's, vigil/plan.h).  The state first gives the solver's copy of
  // the problem the terms its solves appended; then, when its layout describes
  // the problem, its iterate, duals, penalties and bookkeeping continue that
  // solve exactly (summary.warm_start_status kResumed; a state holding only
  // duals and penalties: kDualsOnly, from `trajectory`).  A state that
  // does not describe the problem is ignored with the reason
  // (kIgnored): the solve then starts cold from `trajectory`.
  void WarmStart(const Trajectory& trajectory, SolverState state);
  // The next Solve starts cold from the trajectory it is given (the
  // default, and the case after every Solve).
  void ColdStart();

  // Constraints were appended to the problem (Problem::Add...) since Setup
  // or the last call: rebuilds the structure for them and extends state()
  // by their rows (z = P(D(q)) for a separable constraint, 0 for a union's
  // row, u = 0, rho = the solve's starting penalty), keeping the duals and
  // penalties of the others; WarmStart(q, state()) then resumes from them
  // (kDualsOnly).  Returns "" or why not (state() is then empty).
  std::string AppendConstraints(const Trajectory& q);

  // Solves from *trajectory (its fixed positions are overwritten with the
  // problem's), or from the warm start, and writes the result there.  A
  // cold solve starts from the problem's own terms, whatever earlier solves
  // appended, so that it gives what a new solver would.
  void Solve(Trajectory* trajectory, SolverSummary* summary);

  // The state at the end of the last solve (empty before any).
  const SolverState& state() const;
  // The problem's state layout now: per constraint its name, rows of z
  // and u, and terms.
  std::vector<StateBlock> layout() const;
  const SolverOptions& options() const;
  bool is_setup() const;

 private:
  friend void Solve(const SolverOptions& options, const Problem* problem,
                    Trajectory* trajectory, SolverSummary* summary,
                    SolverState* state);
  // Setup's validation and bookkeeping only (the one-shot Solve below).
  std::string Adopt(const SolverOptions& options, const Problem* problem);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Solves `problem` from the initial guess in *trajectory and writes the
// result there: a Solver set up for `options` and `problem` (the solve
// builds the structure and analysis once), WarmStart(*trajectory, *state)
// when `state` is not null and not empty, and Solve; on return *state
// (when not null) holds the final state.  The problem is left as it is.
void Solve(const SolverOptions& options, const Problem* problem,
           Trajectory* trajectory, SolverSummary* summary,
           SolverState* state = nullptr);

}  // namespace vigil

#endif  // VIGIL_SOLVER_H_

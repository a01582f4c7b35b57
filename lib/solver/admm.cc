#include "solver/admm.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <ostream>

#include "solver/initial_repair.h"
#include "solver/penalty.h"
#include "solver/polish.h"
#include "solver/structure_builder.h"
#include "verify/verify_unless_stopped.h"

namespace vigil::internal {
namespace {

constexpr int kPolishRetryInterval = 5;
// rho_0 is at least this times the least-squares objective terms' mean
// Gauss-Newton curvature (path energy: about 2 per coordinate).
constexpr double kCurvatureRho = 1.0;

SolverOptions InnerOptions(const SolverOptions& options) {
  SolverOptions inner = options;
  if (options.method == SolverMethod::kAugmentedLagrangian) {
    inner.proximal_weight = 0.0;
  }
  return inner;
}

double ObjectiveAt(const Problem& problem, const Trajectory& q,
                   const SolverOptions& options) {
  EvaluateOptions evaluate;
  evaluate.num_threads = options.num_threads;
  double sum = 0.0;
  for (int i = 0; i < problem.num_objective_terms(); ++i) {
    sum += problem.objective_term(i).Evaluate(q, nullptr, evaluate);
  }
  return sum;
}

}  // namespace

double MeanTravelBound(const Problem& problem) {
  double sum = 0.0;
  int count = 0;
  for (int a = 0; a < problem.num_agents(); ++a) {
    const double v = problem.max_step(a);
    if (std::isfinite(v) && v > 0.0) sum += v, ++count;
  }
  return count > 0 ? sum / count : 1.0;
}

Admm::Admm(const SolverOptions& options, Problem* problem,
           Trajectory* trajectory, SolverSummary* summary, SolverState* state,
           SymbolicCache* cache)
    : options_(options),
      inner_options_(InnerOptions(options)),
      problem_(*problem),
      q_(*trajectory),
      summary_(*summary),
      state_(state),
      start_(std::chrono::steady_clock::now()),
      stop_(start_, options.time_limit_seconds, options.stop_flag),
      num_constraints_(problem->num_constraints()),
      layout_(*problem),
      cache_(*cache),
      q_step_(*problem, layout_, inner_options_, &times_),
      penalty_(PenaltyRule::FromSolverOptions(options)),
      detector_(options.infeasibility_window, options.infeasibility_threshold,
                options.adaptive_rho, options.max_rho),
      guard_(options.divergence_factor, options.divergence_iterations,
             options.feasibility_tolerance) {
  q_step_.SetStopCondition(&stop_);
}

// The problem's waypoint segments are measured whole again.
Admm::~Admm() { reachability_.RestoreSegments(&problem_); }

double Admm::Seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                       start_)
      .count();
}

int Admm::constraint_rows() const { return rows_->num_rows(); }

std::vector<double> Admm::AdmmValuesAt(const Trajectory& q) {
  StackedValues values;
  jacobian_->Evaluate(q, false, &values);
  std::vector<double> w;
  rows_->Transform(&values, false, &w);
  return w;
}

// z and u on the stacked rows of separable constraints (zero elsewhere),
// for polishing, which works on D itself.
void Admm::ExpandToStackedRows(std::vector<double>* z,
                               std::vector<double>* u) const {
  const int rows = num_constraints_ > 0
                       ? jacobian_->function_row_end(num_constraints_ - 1)
                       : 0;
  z->assign(rows, 0.0);
  u->assign(rows, 0.0);
  for (int c = 0; c < num_constraints_; ++c) {
    if (rows_->scalar(c)) continue;
    const int from = rows_->row_begin(c);
    const int count = rows_->row_end(c) - from;
    const int to = jacobian_->function_row_begin(c);
    std::copy_n(z_.begin() + from, count, z->begin() + to);
    std::copy_n(u_.begin() + from, count, u->begin() + to);
  }
}

// rho_0 = max(initial_rho / L^2, c_bar): L the agents' mean travel bound
// in the problem's length unit (1 when unbounded), c_bar the mean diagonal
// of J_r^T J_r of the least-squares objective terms at the initial guess
// (the information objective has none: its clipped curvature blocks vary
// too much between a straight line and a plan to set a scale).  rho weighs
// squared lengths against the objective: a problem drawn in millimetres needs
// 10^6 times the rho of the same problem in metres, and a stiff objective (path
// energy, curvature ~2 per coordinate) needs a rho on its own scale.
double Admm::StartingRho() {
  if (starting_rho_ > 0.0) return starting_rho_;
  const double length = LengthScale();
  const double rho = std::max(options_.initial_rho / (length * length),
                              kCurvatureRho * ObjectiveCurvatureScale());
  starting_rho_ = std::isfinite(rho)
                      ? std::clamp(rho, options_.min_rho, options_.max_rho)
                      : options_.initial_rho;
  return starting_rho_;
}

// L: the agents' mean travel bound (1 when unbounded).
double Admm::LengthScale() const { return MeanTravelBound(problem_); }

// row_offsets_[c] = first ADMM row of constraint c, [C] = all rows; set
// when the structure is built, so that no iteration allocates them.
void Admm::UpdateRowOffsets() {
  row_offsets_.assign(num_constraints_ + 1, 0);
  for (int c = 0; c < num_constraints_; ++c) {
    row_offsets_[c] = rows_->row_begin(c);
  }
  row_offsets_[num_constraints_] = constraint_rows();
}

// The mean diagonal entry of J_r^T J_r at q_, J_r the Jacobian of the
// least-squares objective terms' residuals (0 without any).
double Admm::ObjectiveCurvatureScale() const {
  const int n = layout_.num_variables();
  if (n == 0) return 0.0;
  double trace = 0.0;
  StackedValues values;
  jacobian_->Evaluate(q_, true, &values);
  for (int g = 0; g < jacobian_->num_terms(); ++g) {
    const auto& term = jacobian_->term(g);
    if (term.function < num_constraints_) continue;
    const double* block = values.jacobian.data() + term.block_begin;
    for (int k = 0; k < term.rows * term.num_columns; ++k) {
      trace += block[k] * block[k];
    }
  }
  return trace / n;
}

// The verifier's violation of each constraint, in problem order (its
// report lists the start/goal rows first).
std::span<const double> Admm::ConstraintViolations() {
  violations_.assign(num_constraints_, 0.0);
  const size_t first = report_.constraints.size() >= violations_.size()
                           ? report_.constraints.size() - violations_.size()
                           : 0;
  for (size_t c = 0;
       c < violations_.size() && first + c < report_.constraints.size(); ++c) {
    violations_[c] = report_.constraints[first + c].violation;
  }
  return violations_;
}

double Admm::RhoMean() const {
  if (rho_.empty()) return 0.0;
  double log_sum = 0.0;
  for (const double r : rho_) log_sum += std::log(r);
  return std::exp(log_sum / static_cast<double>(rho_.size()));
}

void Admm::Prepare() {
  ScopedTimer timer(&times_.setup);
  BuildStructure(/*may_stop=*/false);  // no solve yet: no limit to keep
}

void Admm::BuildStructure(bool may_stop) {
  ScopedTimer timer(&times_.analysis);
  // In the set-up (no structure yet) a stop cuts the build short and the
  // solve ends with the start; later builds keep the state consistent.
  SolverStructure built = BuildSolverStructure(
      problem_, layout_, reachability_, options_.num_threads,
      may_stop && !jacobian_ ? StopPredicate(&stop_) : nullptr);
  if (!built.normal) return;
  jacobian_ = std::move(built.jacobian);
  rows_ = std::move(built.rows);
  UpdateRowOffsets();
  std::unique_ptr<NormalMatrix> normal = std::move(built.normal);
  // Appended terms often fall inside the existing pattern (a zone term
  // on a segment whose positions are already coupled by travel terms), and
  // a solver's later solves start on the pattern it analysed: the symbolic
  // factorisation is then still valid.
  normal_ = std::move(normal);
  // CHOLMOD's analysis cannot be interrupted: it is refused when it would
  // end past the limit (the q-step then stops before using it).
  if (!cache_.Reuse(*normal_) &&
      !(may_stop &&
        stop_.WouldOverrun(cache_.cholesky().PredictedAnalysisSeconds(
                               static_cast<double>(normal_->num_nonzeros())),
                           "the symbolic analysis")) &&
      cache_.Analyze(*normal_)) {
    ++times_.num_analyses;
  }
  q_step_.Bind(jacobian_.get(), rows_.get(), normal_.get(), &cache_.cholesky());
}

// Appends the terms that constraints add for the current trajectory; rows of
// existing terms keep their z and u, new rows start at z = P(D), u = 0.
void Admm::RefreshTerms() {
  ScopedTimer timer(&times_.terms);
  // A stop may cut the update short at any time: the terms appended so far
  // are valid terms, and a later update appends the rest.
  TermUpdateOptions update;
  update.cancel = StopPredicate(&stop_);
  const bool added = UpdateConstraintTerms(&problem_, q_, update);
  if (!added && jacobian_) return;
  if (!jacobian_ && stop_.reason() != StopReason::kNone) return;
  // A constraint's measure may read its terms; the objective at verified_
  // does not, and stays known.
  report_stale_ = true;
  std::vector<int> old_begin, old_end;
  for (int c = 0; rows_ && c < num_constraints_; ++c) {
    old_begin.push_back(rows_->row_begin(c));
    old_end.push_back(rows_->row_end(c));
  }
  const bool had_structure = static_cast<bool>(jacobian_);
  if (!had_structure) stop_.set_phase(SolvePhase::kStructure);
  BuildStructure();
  if (!had_structure) return;
  const std::vector<double> w = AdmmValuesAt(q_);
  std::vector<double> z(constraint_rows()), u(constraint_rows(), 0.0);
  for (int c = 0; c < num_constraints_; ++c) {
    std::copy(u_.begin() + old_begin[c], u_.begin() + old_end[c],
              u.begin() + rows_->row_begin(c));
  }
  std::vector<double> v(constraint_rows());
  for (size_t r = 0; r < v.size(); ++r) v[r] = w[r] + u[r];
  rows_->Project(v.data(), z.data());
  for (int c = 0; c < num_constraints_; ++c) {
    std::copy(z_.begin() + old_begin[c], z_.begin() + old_end[c],
              z.begin() + rows_->row_begin(c));
  }
  z_ = std::move(z);
  u_ = std::move(u);
  z_prev_ = z_;
  target_.resize(z_.size());
  detector_.Reset(*rows_, u_, rho_);
}

void Admm::InitializeDuals() {
  const int m = constraint_rows();
  StartingRho();  // at the initial guess, warm start or not
  RestoreDuals();
  if (z_.empty() && m > 0) {
    const std::vector<double> w = AdmmValuesAt(q_);
    z_.resize(m);
    rows_->Project(w.data(), z_.data());
    u_.assign(m, 0.0);
    rho_.assign(num_constraints_, StartingRho());
  }
  z_prev_ = z_;
  target_.resize(m);
  detector_.Reset(*rows_, u_, rho_);
}

void Admm::UpdateDuals() {
  ScopedTimer timer(&times_.duals);
  const std::vector<double>& w = q_step_.current().admm_values;
  z_prev_ = z_;
  for (size_t r = 0; r < u_.size(); ++r) u_[r] += w[r];  // u holds v = w + u
  rows_->Project(u_.data(), z_.data());
  for (size_t r = 0; r < u_.size(); ++r) u_[r] -= z_[r];
}

void Admm::set_start(std::chrono::steady_clock::time_point start) {
  start_ = start;
  stop_ = StopCondition(start, options_.time_limit_seconds, options_.stop_flag);
}

void Admm::Run() {
  times_.setup += Seconds();  // since the solve began (set_start)
  summary_ = SolverSummary();
  stop_.set_phase(SolvePhase::kSetUp);
  std::optional<ScopedTimer> setup(std::in_place, &times_.setup);
  if (std::string error = options_.Validate(); !error.empty()) {
    summary_.status = SolverStatus::kInvalidInput;
    summary_.message = "invalid options: " + error;
    return;
  }
  if (!q_.SameShape(problem_.NewTrajectory())) {
    summary_.status = SolverStatus::kInvalidInput;
    summary_.message = "the trajectory's shape does not match the problem";
    return;
  }
  problem_.ApplyFixedPositions(&q_);
  if (!AllFinite(q_.data())) {
    summary_.status = SolverStatus::kInvalidInput;
    summary_.message = "the initial trajectory has non-finite values";
    return;
  }
  if (appended_from_.empty()) {
    for (int c = 0; c < num_constraints_; ++c) {
      appended_from_.push_back(problem_.constraint(c).num_terms());
    }
  }
  EvaluateStart();
  if (StoppedDuringSetUp()) return;
  if (InitialRepairOn(options_) && (state_ == nullptr || state_->empty())) {
    RepairStart();
  }
  if (StoppedDuringSetUp()) return;
  if (options_.presolve) {
    ScopedTimer timer(&times_.presolve);
    reachability_ = Reachability(problem_, options_.feasibility_tolerance);
    // The augmented Lagrangian only: ADMM's path is a knife edge on some
    // problems (the millimetre case of the robustness tests ends
    // INFEASIBLE with the restriction, as it does without it at
    // proximal_weight 0.099 or initial_rho 2.4e-4).
    if (options_.method == SolverMethod::kAugmentedLagrangian) {
      reachability_.RestrictSegments(&problem_);
    }
  }
  stop_.set_phase(SolvePhase::kTerms);
  if (StoppedDuringSetUp()) return;
  RefreshTerms();
  stop_.set_phase(SolvePhase::kStart);
  if (StoppedDuringSetUp()) return;
  if (options_.method == SolverMethod::kAugmentedLagrangian) {
    StartSafeguarded();
    if (StoppedDuringSetUp()) return;
  }
  InitializeDuals();
  duals_ready_ = true;
  if (StoppedDuringSetUp()) return;
  last_finite_ = q_;
  if (report_stale_) {  // new terms: a user's constraint may measure them
    VerifyIterate();
    verified_objective_ = summary_.initial_objective;
  }
  guard_.Start(q_, summary_.initial_objective, report_.worst, LengthScale());
  if (resume_ && !RestoreCarry(state_->carry)) UseDualsOnly();
  if (!Presolve()) return;
  if (layout_.num_variables() == 0) {
    VerifyIterate();
    Finish(report_.worst <= options_.feasibility_tolerance
               ? SolverStatus::kConverged
               : SolverStatus::kInfeasible,
           "no free positions: the fixed trajectory was only verified");
    return;
  }
  if (options_.log) {
    *options_.log << "iter   objective     primal       dual         rho"
                     "          violation    inner  time(s)\n";
  }
  setup.reset();
  stop_.set_phase(SolvePhase::kIterations);
  stop_.set_reserve(verify_seconds_ + objective_seconds_);
  const bool safeguarded =
      options_.method == SolverMethod::kAugmentedLagrangian;
  for (int k = first_iteration_ + 1;
       k <= first_iteration_ + options_.max_iterations; ++k) {
    if ((safeguarded ? IterateSafeguarded(k) : Iterate(k)) == Next::kStop) {
      return;
    }
  }
  // Not converged, but the plan can still be made feasible: the status
  // stays kMaxIterations, the summary says whether polishing succeeded.
  // Only near a solution (residuals at the acceptable level): from far
  // away every polishing iteration, a factorisation and a verification,
  // fails (300x1000 after 3 iterations: 30 of them, 41 of the 78 s).
  std::string message =
      "reached max_iterations = " + std::to_string(options_.max_iterations);
  // This polish is no iteration: the state records the iterations' own.
  const int last_iteration_polish = last_polish_iteration_;
  if (options_.polish && report_.worst > options_.feasibility_tolerance &&
      residuals_.Converged(options_.acceptable_residual_factor) &&
      TryPolish()) {
    message += "; the last iterate was polished to feasibility";
  }
  last_polish_iteration_ = last_iteration_polish;
  if (stop_.reason() != StopReason::kNone) return FinishStopped();
  Finish(SolverStatus::kMaxIterations, message);
}

// Logs the presolve's findings; ends the solve when a union has no
// reachable member.
bool Admm::Presolve() {
  ScopedTimer timer(&times_.presolve);
  summary_.presolve_excluded_terms = reachability_.num_excluded_terms();
  for (int c = 0; options_.log && c < num_constraints_; ++c) {
    if (!reachability_.note(c).empty()) {
      *options_.log << "presolve: " << reachability_.note(c) << "\n";
    }
  }
  if (reachability_.unreachable().empty()) return true;
  VerifyIterate();
  std::string message = "presolve:";
  for (const UnreachableConstraint& u : reachability_.unreachable()) {
    message += " " + u.message + ";";
  }
  message.pop_back();
  Finish(SolverStatus::kInfeasible, message);
  return false;
}

// Counts iteration k's q-step; a numerical failure ends the solve with the
// last finite iterate, a stop inside the q-step with the current one.
Admm::Next Admm::AcceptStep(int k, const QStepResult& step) {
  summary_.inner_iterations += step.iterations;
  summary_.objective_evaluations += step.objective_evaluations;
  summary_.max_iteration_objective_evaluations = std::max(
      summary_.max_iteration_objective_evaluations, step.objective_evaluations);
  summary_.iterations = k;
  if (step.numerical_failure || !AllFinite(q_.data())) {
    q_ = last_finite_;
    Finish(SolverStatus::kNumericalFailure,
           step.message.empty() ? "non-finite iterate" : step.message);
    return Next::kStop;
  }
  last_finite_ = q_;
  if (step.stopped) {
    FinishStopped();
    return Next::kStop;
  }
  return Next::kContinue;
}

Admm::Next Admm::Iterate(int k) {
  const QStepResult step = RunQStep();
  if (AcceptStep(k, step) == Next::kStop) return Next::kStop;
  UpdateDuals();
  {
    ScopedTimer timer(&times_.residuals);
    residuals_.Compute(*rows_, q_step_.current().stacked,
                       q_step_.current().admm_values, layout_.num_variables(),
                       z_, z_prev_, u_, rho_, options_);
  }
  if (!VerifyIterateUnlessStopped()) {
    FinishStopped();
    return Next::kStop;
  }
  if (report_.worst <= options_.feasibility_tolerance) polish_failed_ = false;
  RecordIteration(k);
  if (Diverged(k)) return Next::kStop;
  if (CheckConvergence(step) == Next::kStop) return Next::kStop;
  if (CheckStops(k,
                 "the duals of the constraints listed grow linearly while the "
                 "primal residual stalls") == Next::kStop) {
    return Next::kStop;
  }
  if (k % options_.rho_update_interval == 0) {
    ScopedTimer timer(&times_.penalty);
    // After a failed polish the residuals are within their tolerances but
    // the plan is not feasible: the violated constraints' rho is raised.
    penalty_.Update(k,
                    PenaltyRule::Measurement::Of(
                        residuals_, polish_failed_ ? ConstraintViolations()
                                                   : std::span<const double>()),
                    *rows_, StartingRho(), &rho_, &u_);
  }
  RefreshTerms();
  return Next::kContinue;
}

QStepResult Admm::RunQStep(const QStepLimits* limits) {
  ScopedTimer timer(&times_.q_step);
  return limits == nullptr ? q_step_.Run(rho_, u_, &q_)
                           : q_step_.Run(rho_, u_, &q_, *limits);
}

// Verifies q_ into report_.  Ending the solve after an iteration takes one
// more verification and objective evaluation: the stop condition keeps
// their measured time back from the limit.
void Admm::VerifyIterate() { VerifyIterateUntil({}); }

// VerifyIterate unless `stopped` cuts it short: false, report_ unchanged.
bool Admm::VerifyIterateUntil(const std::function<bool()>& stopped) {
  const double before = times_.verifier;
  std::optional<VerificationReport> report;
  {
    ScopedTimer timer(&times_.verifier);
    report = VerifyUnlessStopped(problem_, q_, stopped);
  }
  if (!report) return false;
  report_ = std::move(*report);
  report_stale_ = false;
  if (q_.data() != verified_) {
    verified_ = q_.data();
    verified_objective_ = std::numeric_limits<double>::quiet_NaN();
  }
  verify_seconds_ = times_.verifier - before;
  // In the set-up the plan to return is the start, already evaluated:
  // nothing to keep back until the iterations move it.
  if (stop_.phase() == SolvePhase::kIterations) {
    stop_.set_reserve(verify_seconds_ + objective_seconds_);
  }
  return true;
}

// Without a current report (none yet, or new terms made it stale), the
// verification runs to its end.
bool Admm::VerifyIterateUnlessStopped() {
  if (report_stale_ || verified_.size() != q_.data().size()) {
    VerifyIterate();
    return true;
  }
  if (VerifyIterateUntil(StopPredicate(&stop_))) return true;
  q_.data() = verified_;
  return false;
}

// The start's objective and verification come first in the set-up: from
// then on a stop ends the solve with nothing more to evaluate, and the
// time limit keeps their measured time back for the end of the solve.
void Admm::EvaluateStart() {
  const auto objective_start = std::chrono::steady_clock::now();
  summary_.initial_objective = ObjectiveAt(problem_, q_, options_);
  objective_seconds_ = std::chrono::duration<double>(
                           std::chrono::steady_clock::now() - objective_start)
                           .count();
  VerifyIterate();
  verified_objective_ = summary_.initial_objective;
}

// The initial repair; a stop during it returns the start as it was (its
// evaluation known), a repaired start is evaluated again.
void Admm::RepairStart() {
  stop_.set_phase(SolvePhase::kInitialRepair);
  const Trajectory start = q_;
  const int detours = RepairInitialGuess(problem_, &q_, &stop_);
  stop_.set_phase(SolvePhase::kSetUp);
  if (stop_.reason() != StopReason::kNone) {
    q_ = start;
    return;
  }
  summary_.initial_detours = detours;
  if (detours > 0) EvaluateStart();
}

// Before the duals exist the plan is the start, evaluated.
bool Admm::StoppedDuringSetUp() {
  if (stop_.Check() == StopReason::kNone) return false;
  FinishStopped();
  return true;
}

// The infeasibility detector's verdict on this iteration's duals, when the
// verifier also sees a violation and no verified-feasible iterate has been
// seen (one proves the problem feasible and overrules it).
bool Admm::DualsGrowInfeasibly() {
  if (!options_.detect_infeasibility || num_constraints_ == 0) return false;
  ScopedTimer timer(&times_.penalty);
  return detector_.Record(*rows_, q_step_.current().stacked,
                          layout_.num_variables(), u_, rho_) &&
         report_.worst > options_.feasibility_tolerance &&
         !guard_.has_feasible();
}

// Ends the solve with the current iterate when the stop condition fired.
void Admm::FinishStopped() {
  Finish(stop_.reason() == StopReason::kUserStop ? SolverStatus::kUserStop
                                                 : SolverStatus::kTimeLimit,
         stop_.message());
}

// After iteration k was verified and recorded: the infeasibility verdict,
// the callbacks and the stop condition (time limit, signals).
Admm::Next Admm::CheckStops(int k, const char* infeasible_message) {
  if (DualsGrowInfeasibly()) {
    Finish(SolverStatus::kInfeasible, infeasible_message);
    return Next::kStop;
  }
  if (CallbacksAskToStop(k)) {
    Finish(SolverStatus::kUserStop, "a callback asked to stop");
    return Next::kStop;
  }
  if (stop_.Check() != StopReason::kNone) {
    FinishStopped();
    return Next::kStop;
  }
  return Next::kContinue;
}

Admm::Next Admm::CheckConvergence(const QStepResult& step) {
  const bool strict = residuals_.Converged() && step.stationary;
  // The acceptable level loosens every test, stationarity included (as
  // IPOPT's acceptable_dual_inf_tol): without it a slowly moving iterate
  // with small residuals looked converged far from any optimum.
  const double factor = options_.acceptable_residual_factor;
  acceptable_count_ =
      residuals_.Converged(factor) && step.initial_gradient_ratio <= factor
          ? acceptable_count_ + 1
          : 0;
  const bool acceptable = options_.acceptable_iterations > 0 &&
                          acceptable_count_ >= options_.acceptable_iterations;
  if (!strict && !acceptable) return Next::kContinue;
  return AcceptOrPolish(
      strict, strict ? "residuals and stationarity within tolerance"
                     : "residuals within " +
                           std::to_string(options_.acceptable_residual_factor) +
                           " x tolerance for " +
                           std::to_string(options_.acceptable_iterations) +
                           " iterations (acceptable level)");
}

// The residual tests hold (strictly or at the acceptable level): the solve
// ends when the verifier accepts the iterate, polished if need be.
Admm::Next Admm::AcceptOrPolish(bool strict, const std::string& level) {
  summary_.acceptable_level = !strict;
  if (report_.worst <= options_.feasibility_tolerance) {
    Finish(SolverStatus::kConverged, level + "; verifier within tolerance");
    return Next::kStop;
  }
  // An outer iteration of the augmented Lagrangian is a full inner solve:
  // polishing may be retried after each.
  const int retry = options_.method == SolverMethod::kAugmentedLagrangian
                        ? 1
                        : kPolishRetryInterval;
  if (!options_.polish ||
      summary_.iterations - last_polish_iteration_ < retry) {
    return Next::kContinue;
  }
  if (!TryPolish()) {
    polish_failed_ = true;
    return Next::kContinue;
  }
  Finish(SolverStatus::kConverged, level + "; polished to feasibility");
  return Next::kStop;
}

// Polishes q_ onto the violated and active constraints; q_ changes only
// when the verifier then accepts it.
bool Admm::TryPolish() {
  ScopedTimer timer(&times_.polish);
  last_polish_iteration_ = summary_.iterations;
  PolishSettings settings;
  settings.tolerance = options_.feasibility_tolerance;
  settings.margin = options_.polish_margin;
  settings.max_iterations = options_.max_polish_iterations;
  settings.stop = &stop_;
  const double before = ObjectiveAt(problem_, q_, options_);
  std::vector<double> z, u;
  ExpandToStackedRows(&z, &u);
  const PolishResult polish =
      Polish(problem_, layout_, *jacobian_, normal_.get(), &cache_.cholesky(),
             num_constraints_, reachability_, z, u, settings, &times_, &q_);
  summary_.polish_ran = true;
  summary_.polish_succeeded = polish.success;
  summary_.polish_iterations = polish.iterations;
  summary_.polish_max_displacement = polish.max_displacement;
  summary_.polish_objective_change =
      polish.success ? ObjectiveAt(problem_, q_, options_) - before : 0.0;
  return polish.success;
}

void Admm::RecordIteration(int k) {
  const PointEvaluation& current = q_step_.current();
  summary_.objective_history.push_back(current.objective);
  summary_.primal_residual_history.push_back(residuals_.primal());
  summary_.dual_residual_history.push_back(residuals_.dual());
  summary_.rho_history.push_back(RhoMean());
  summary_.violation_history.push_back(report_.worst);
  if (!options_.log) return;
  char line[160];
  std::snprintf(line, sizeof(line),
                "%4d  %12.6e  %11.4e  %11.4e  %11.4e  %11.4e  %5d  %7.3f\n", k,
                current.objective, residuals_.primal(), residuals_.dual(),
                RhoMean(), report_.worst, summary_.inner_iterations, Seconds());
  *options_.log << line;
}

bool Admm::CallbacksAskToStop(int k) {
  if (options_.callbacks.empty()) return false;
  ScopedTimer timer(&times_.callbacks);
  IterationSummary it;
  it.iteration = k;
  it.objective = q_step_.current().objective;
  it.primal_residual = residuals_.primal();
  it.dual_residual = residuals_.dual();
  it.rho = RhoMean();
  it.worst_violation = report_.worst;
  it.seconds = Seconds();
  it.trajectory = &q_;
  bool stop = false;
  for (const IterationCallback& callback : options_.callbacks) {
    stop |= callback(it) == CallbackResult::kStop;
  }
  return stop;
}

// Records iterate k; true (the solve ended kDiverged) when the iterates
// left the problem's scale.
bool Admm::Diverged(int k) {
  verified_objective_ = q_step_.current().objective;  // q_ was just verified
  if (!guard_.Record(k, q_, verified_objective_, report_.worst)) {
    return false;
  }
  char line[160];
  std::snprintf(line, sizeof(line),
                "diverged: worst violation above %.3g m for %d iterations "
                "(%.3g m now)",
                guard_.bound(), options_.divergence_iterations, report_.worst);
  Finish(SolverStatus::kDiverged, line);
  return true;
}

// The returned trajectory: after divergence the best iterate seen (the
// best feasible one, else the least violated); otherwise the best feasible
// iterate seen when it beats the last one (or the last is infeasible).
void Admm::ReturnBestIterate(SolverStatus status) {
  if (status == SolverStatus::kDiverged) {
    q_ = guard_.has_feasible() ? guard_.best_feasible()
                               : guard_.least_violated();
    if (guard_.has_feasible()) {
      summary_.best_feasible_iteration = guard_.best_feasible_iteration();
    }
    return;
  }
  if (!guard_.has_feasible()) return;
  // The last iterate's verification and objective, as the guard recorded
  // them, unless q_ changed since (polished, or stopped inside a q-step).
  if (report_stale_ || q_.data() != verified_) VerifyIterate();
  if (report_.worst <= options_.feasibility_tolerance &&
      VerifiedObjective() <= guard_.best_feasible_objective()) {
    return;
  }
  q_ = guard_.best_feasible();
  summary_.best_feasible_iteration = guard_.best_feasible_iteration();
}

// The objective at verified_ (== q_), evaluated only when not known.
double Admm::VerifiedObjective() {
  if (std::isnan(verified_objective_)) {
    verified_objective_ = ObjectiveAt(problem_, q_, options_);
  }
  return verified_objective_;
}

void Admm::Finish(SolverStatus status, const std::string& message) {
  ScopedTimer timer(&times_.finish);
  if (status != SolverStatus::kInvalidInput &&
      status != SolverStatus::kMemoryLimit) {
    ReturnBestIterate(status);
  }
  summary_.status = status;
  summary_.message = message;
  if (summary_.best_feasible_iteration >= 0) {
    summary_.message += "; returned the best feasible iterate (iteration " +
                        std::to_string(summary_.best_feasible_iteration) + ")";
  }
  if (status != SolverStatus::kConverged) summary_.acceptable_level = false;
  if (!summary_.warm_start.empty() && summary_.warm_start != "used") {
    summary_.message += "; warm start " + summary_.warm_start;
  }
  if (report_stale_ || q_.data() != verified_) VerifyIterate();
  summary_.final_objective = VerifiedObjective();
  const VerificationReport& report = report_;
  const std::span<const double> violations = ConstraintViolations();
  summary_.worst_violation = report.worst;
  summary_.final_primal_residual = residuals_.primal();
  summary_.final_dual_residual = residuals_.dual();
  summary_.num_variables = layout_.num_variables();
  summary_.num_constraints = num_constraints_;
  // A stop during the set-up may come before the structure.
  summary_.num_constraint_rows = rows_ ? constraint_rows() : 0;
  summary_.num_terms = jacobian_ ? jacobian_->num_terms() : 0;
  summary_.jacobian_nonzeros = jacobian_ ? jacobian_->num_nonzeros() : 0;
  summary_.normal_nonzeros = normal_ ? normal_->num_nonzeros() : 0;
  summary_.constraints.clear();
  for (int c = 0; c < num_constraints_; ++c) {
    const Constraint& constraint = problem_.constraint(c);
    ConstraintReport row;
    row.name = constraint.name();
    row.type = constraint.type();
    row.violation = violations[c];
    if (c < static_cast<int>(detector_.growth().size())) {
      row.dual_growth = detector_.growth()[c];
    }
    if (c < static_cast<int>(rho_.size())) row.rho = rho_[c];
    if (c < static_cast<int>(residuals_.constraints().size())) {
      row.primal_residual = residuals_.constraints()[c].primal;
    }
    row.presolve_note = reachability_.note(c);
    summary_.constraints.push_back(row);
  }
  if (status == SolverStatus::kInfeasible) {
    for (const UnreachableConstraint& u : reachability_.unreachable()) {
      summary_.infeasible_constraints.push_back(
          problem_.constraint(u.constraint).name());
    }
    for (const int c : detector_.at_fault()) {
      summary_.infeasible_constraints.push_back(problem_.constraint(c).name());
    }
    if (layout_.num_variables() == 0) {
      // Nothing was optimised: the culprits are what the fixed plan violates.
      for (const ConstraintViolation& v : report.constraints) {
        if (v.violation > options_.feasibility_tolerance) {
          summary_.infeasible_constraints.push_back(v.name);
        }
      }
    }
  }
  // Before the duals, the caller's state still describes the solve.
  if (state_ != nullptr && duals_ready_) SaveState(state_);
}

void Admm::RecordPhaseTimes() {
  SolverSummary& s = summary_;
  s.objective_seconds = times_.objective;
  s.jacobian_seconds = times_.jacobian;
  s.normal_assembly_seconds = times_.normal_assembly;
  s.factorization_seconds = times_.factorization;
  s.projection_seconds = times_.projection;
  s.q_step_seconds = times_.q_step;
  s.setup_seconds = times_.setup;
  s.presolve_seconds = times_.presolve;
  s.analysis_seconds = times_.analysis;
  s.dual_update_seconds = times_.duals;
  s.residual_seconds = times_.residuals;
  s.verifier_seconds = times_.verifier;
  s.penalty_seconds = times_.penalty;
  s.terms_seconds = times_.terms;
  s.callback_seconds = times_.callbacks;
  s.polish_seconds = times_.polish;
  s.finish_seconds = times_.finish;
  s.num_factorizations = times_.num_factorizations;
  s.num_analyses = times_.num_analyses;
  s.total_seconds = Seconds();
}

}  // namespace vigil::internal

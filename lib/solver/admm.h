// The ADMM outer loop (Algorithm 1 with the generalisation of Eq. 7a-7c).
#ifndef VIGIL_SOLVER_ADMM_H_
#define VIGIL_SOLVER_ADMM_H_

#include <chrono>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "solver/admm_carry.h"
#include "solver/admm_constraints.h"
#include "solver/infeasibility_detector.h"
#include "solver/iterate_guard.h"
#include "solver/normal_matrix.h"
#include "solver/penalty.h"
#include "solver/phase_timer.h"
#include "solver/q_step.h"
#include "solver/reachability.h"
#include "solver/residuals.h"
#include "solver/sparse_cholesky.h"
#include "solver/stacked_jacobian.h"
#include "solver/state_carry.h"
#include "solver/stop_condition.h"
#include "solver/symbolic_cache.h"
#include "solver/variable_layout.h"
#include "vigil/solver.h"
#include "vigil/verifier.h"

namespace vigil::internal {

// L: the agents' mean travel bound (finite positive ones; 1 when none).
double MeanTravelBound(const Problem& problem);

class Admm {
 public:
  // `state`: in, the warm start (null or empty: cold); out, the final
  // state.  `cache` keeps the symbolic analysis across solves.
  Admm(const SolverOptions& options, Problem* problem, Trajectory* trajectory,
       SolverSummary* summary, SolverState* state, SymbolicCache* cache);
  ~Admm();
  Admm(const Admm&) = delete;
  Admm& operator=(const Admm&) = delete;
  void Run();
  // Builds the structure of the problem's current terms and analyses it
  // (into the cache), without solving.
  void Prepare();
  // rho_0, the penalty a solve of the problem from the trajectory (its
  // fixed positions applied) starts its constraints from: what rows
  // appended to a state without it start from.  Builds the structure.
  double StartingPenalty();
  // Constraint c's terms from appended_from[c] on are listed as appended in
  // the state (StateLayoutOf); default: the terms it has at Run().
  void set_appended_from(std::vector<int> appended_from) {
    appended_from_ = std::move(appended_from);
  }
  // The solve began at `start`, before the caller's own checks (the memory
  // estimate): their time counts against the limit and on the set-up's
  // clock.  Default: the construction.
  void set_start(std::chrono::steady_clock::time_point start);
  // Copies the phase clocks and the total time into the summary; called
  // once Run() returned, so that they include its last statements.
  void RecordPhaseTimes();

 private:
  enum class Next { kContinue, kStop };

  bool Presolve();
  // may_stop: the stop condition may cut the set-up's build short and
  // refuse an analysis that would overrun.
  void BuildStructure(bool may_stop = true);
  void InitializeDuals();
  // Warm start (admm_state.cc): the state's duals, penalties and, when it
  // has them, every quantity carried across iterations.
  void RestoreDuals();
  void UseDualsOnly();
  bool RestoreCarry(const Carry& carry);
  AdmmCarry Carried() const;
  void Resume(AdmmCarry carried);
  void SaveState(SolverState* state) const;
  void RefreshTerms();
  void UpdateDuals();
  std::vector<double> AdmmValuesAt(const Trajectory& q);
  void ExpandToStackedRows(std::vector<double>* z,
                           std::vector<double>* u) const;
  Next Iterate(int k);
  // The q-step under its clock; limits null: the options' own.
  QStepResult RunQStep(const QStepLimits* limits = nullptr);
  void VerifyIterate();
  bool VerifyIterateUntil(const std::function<bool()>& stopped);
  // As VerifyIterate, unless a stop cuts it short: then q_ returns to the
  // iterate verified last, so that ending needs no verification; false.
  bool VerifyIterateUnlessStopped();
  // A stop seen during the set-up ends the solve with the start as it is.
  bool StoppedDuringSetUp();
  void EvaluateStart();
  void RepairStart();
  bool DualsGrowInfeasibly();
  void FinishStopped();
  bool TryPolish();
  Next CheckConvergence(const QStepResult& step);
  Next AcceptOrPolish(bool strict, const std::string& level);
  Next CheckStops(int k, const char* infeasible_message);
  Next AcceptStep(int k, const QStepResult& step);
  bool Diverged(int k);
  void ReturnBestIterate(SolverStatus status);
  double LengthScale() const;
  void UpdateRowOffsets();
  double VerifiedObjective();
  // The safeguarded augmented Lagrangian (admm_safeguarded.cc).
  void StartSafeguarded();
  Next IterateSafeguarded(int k);
  Next CheckSafeguardedConvergence(const QStepResult& step);
  double FinalGradientTolerance() const;
  void RecordIteration(int k);
  bool CallbacksAskToStop(int k);
  void Finish(SolverStatus status, const std::string& message);
  double Seconds() const;
  double RhoMean() const;
  double StartingRho();
  double ObjectiveCurvatureScale() const;
  std::span<const double> ConstraintViolations();
  int constraint_rows() const;

  const SolverOptions& options_;
  // The options the q-step sees: the augmented Lagrangian runs it without
  // the proximal term.
  const SolverOptions inner_options_;
  Problem& problem_;
  Trajectory& q_;
  SolverSummary& summary_;
  SolverState* state_;
  std::chrono::steady_clock::time_point start_;
  StopCondition stop_;
  int num_constraints_;
  VariableLayout layout_;
  PhaseTimes times_;
  std::unique_ptr<StackedJacobian> jacobian_;
  std::unique_ptr<AdmmConstraints> rows_;
  std::unique_ptr<NormalMatrix> normal_;
  SymbolicCache& cache_;
  QStepSolver q_step_;
  PenaltyRule penalty_;
  ResidualMeter residuals_;
  InfeasibilityDetector detector_;
  Reachability reachability_;
  std::vector<double> z_, z_prev_, u_, rho_, target_;
  std::vector<double> violations_;  // verifier, per constraint
  Trajectory last_finite_;
  std::vector<double> verified_;     // the positions report_ was measured on
  bool report_stale_ = false;        // terms appended since report_
  double verified_objective_ = 0.0;  // f at verified_; NaN: not evaluated
  std::vector<int> row_offsets_;     // see UpdateRowOffsets
  double objective_seconds_ = 0.0;   // one objective evaluation, measured
  double verify_seconds_ = 0.0;      // the last verification, measured
  VerificationReport report_;
  int last_polish_iteration_ = -1000000;
  int acceptable_count_ = 0;
  int first_iteration_ = 0;  // iterations done before (exact warm start)
  bool resume_ = false;      // the state carries more than duals
  std::vector<int> appended_from_;
  bool finished_ = false;
  bool duals_ready_ = false;    // z, u and rho describe the structure
  double starting_rho_ = 0.0;   // computed once, at the first call
  bool polish_failed_ = false;  // and infeasible since
  IterateGuard guard_;
  // Safeguarded augmented Lagrangian: |grad f(x_0)|_inf (the objective's
  // scale, 1 / s_f per length), L, and V_c of the last outer iteration.
  double gradient_scale_ = 1.0;
  double length_scale_ = 1.0;
  std::vector<double> previous_infeasibility_;
  double previous_objective_ = 0.0;  // at the last outer iteration
  // The residual tolerances with their absolute parts on the scaled
  // problem: primal x L, dual x G_0.
  SolverOptions scaled_tolerances_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_ADMM_H_

// The ADMM outer loop (Algorithm 1 with the generalisation of Eq. 7a-7c).
#ifndef VIGIL_SOLVER_ADMM_H_
#define VIGIL_SOLVER_ADMM_H_

#include <chrono>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "solver/admm_constraints.h"
#include "solver/infeasibility_detector.h"
#include "solver/normal_matrix.h"
#include "solver/phase_timer.h"
#include "solver/q_step.h"
#include "solver/reachability.h"
#include "solver/residuals.h"
#include "solver/sparse_cholesky.h"
#include "solver/stacked_jacobian.h"
#include "solver/stop_condition.h"
#include "solver/variable_layout.h"
#include "vigil/solver.h"
#include "vigil/verifier.h"

namespace vigil::internal {

class Admm {
 public:
  Admm(const SolverOptions& options, Problem* problem, Trajectory* trajectory,
       SolverSummary* summary, SolverState* state);
  void Run();
  // Copies the phase clocks and the total time into the summary; called
  // once Run() returned, so that they include its last statements.
  void RecordPhaseTimes();

 private:
  enum class Next { kContinue, kStop };

  bool Presolve();
  void BuildStructure();
  void InitializeDuals();
  void RefreshTerms();
  void UpdateDuals();
  std::vector<double> AdmmValuesAt(const Trajectory& q);
  void ExpandToStackedRows(std::vector<double>* z,
                           std::vector<double>* u) const;
  Next Iterate(int k);
  QStepResult RunQStep();
  void VerifyIterate();
  bool DualsGrowInfeasibly();
  void FinishStopped();
  bool TryPolish();
  Next CheckConvergence(const QStepResult& step);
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
  SparseCholesky cholesky_;
  QStepSolver q_step_;
  ResidualMeter residuals_;
  InfeasibilityDetector detector_;
  Reachability reachability_;
  std::vector<double> z_, z_prev_, u_, rho_, target_, previous_primal_;
  std::vector<double> violations_;  // verifier, per constraint
  Trajectory last_finite_;
  std::vector<double> verified_;  // the positions report_ was measured on
  double objective_seconds_ = 0.0;  // one objective evaluation, measured
  VerificationReport report_;
  int last_polish_iteration_ = -1000000;
  int acceptable_count_ = 0;
  bool finished_ = false;
  double starting_rho_ = 0.0;   // computed once, at the first call
  bool polish_failed_ = false;  // and infeasible since
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_ADMM_H_

// A stop at every check of a solve, set-up included: whichever check sees
// it, the solve ends with the right status and a complete plan.  The stop
// comes from a hook that counts the checks (no clock), so each test stops
// at the n-th check for every n the solve makes.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "solver/initial_repair.h"
#include "solver/stop_condition.h"
#include "solver_test_problems.h"
#include "stop_plan_checks.h"
#include "support/solver_methods.h"

namespace vigil {
namespace {

using internal::SolvePhase;
using internal::StopCondition;
using testing::ExpectCompletePlan;

// Records the phase of every check; the stop_at-th check (1-based; 0:
// none) stops the solve.
class CountedStop {
 public:
  explicit CountedStop(int stop_at) : stop_at_(stop_at) {
    StopCondition::SetPollHook([this](SolvePhase phase) {
      phases_.push_back(phase);
      return static_cast<int>(phases_.size()) == stop_at_;
    });
  }
  ~CountedStop() { StopCondition::SetPollHook({}); }
  CountedStop(const CountedStop&) = delete;
  CountedStop& operator=(const CountedStop&) = delete;

  const std::vector<SolvePhase>& phases() const { return phases_; }

 private:
  int stop_at_;
  std::vector<SolvePhase> phases_;
};

double ObjectiveOf(const Problem& problem, const Trajectory& q) {
  double sum = 0.0;
  for (int i = 0; i < problem.num_objective_terms(); ++i) {
    sum += problem.objective_term(i).Evaluate(q, nullptr, EvaluateOptions());
  }
  return sum;
}

SolverOptions FewIterations(SolverMethod method) {
  SolverOptions options;
  options.method = method;
  options.max_iterations = 3;
  options.max_outer_inner_iterations = 20;
  return options;
}

struct Stopped {
  SolverSummary summary;
  Trajectory q;
  std::vector<SolvePhase> phases;
};

// Agent a's straight line runs through the box (the initial repair
// reroutes it); b's misses it.
Stopped SolveStoppingAt(int stop_at, const SolverOptions& options) {
  Problem problem = testing::DetourProblem();
  Stopped out{SolverSummary(), problem.StraightLine(), {}};
  CountedStop stop(stop_at);
  Solve(options, &problem, &out.q, &out.summary);
  out.phases = stop.phases();
  return out;
}

class StopAtEveryCheck : public ::testing::TestWithParam<SolverMethod> {};

// Every phase of the set-up is checked, and a stop at any check ends the
// solve USER_STOP with a complete plan, the verifier's violation and the
// objective of that plan, and its phase clocks filled.  A stop before the
// iterations returns the start (unrepaired when it came during the
// repair), after no factorisation.
TEST_P(StopAtEveryCheck, EndsWithACompletePlan) {
  const SolverOptions options = FewIterations(GetParam());
  const Stopped full = SolveStoppingAt(0, options);
  ASSERT_NE(full.summary.status, SolverStatus::kUserStop);
  const std::set<SolvePhase> seen(full.phases.begin(), full.phases.end());
  for (const SolvePhase phase :
       {SolvePhase::kSetUp, SolvePhase::kInitialRepair, SolvePhase::kTerms,
        SolvePhase::kStructure, SolvePhase::kStart, SolvePhase::kIterations}) {
    EXPECT_TRUE(seen.count(phase)) << internal::ToString(phase);
  }
  const Problem problem = testing::DetourProblem();
  for (int n = 1; n <= static_cast<int>(full.phases.size()); ++n) {
    SCOPED_TRACE(n);
    const Stopped stopped = SolveStoppingAt(n, options);
    const SolverSummary& s = stopped.summary;
    ASSERT_EQ(s.status, SolverStatus::kUserStop);
    ASSERT_EQ(static_cast<int>(stopped.phases.size()), n);  // none after it
    ExpectCompletePlan(problem, stopped.q, s);
    EXPECT_DOUBLE_EQ(s.final_objective, ObjectiveOf(problem, stopped.q));
    EXPECT_GT(s.setup_seconds, 0.0);
    EXPECT_LE(s.TimedSeconds(), s.total_seconds);
    const SolvePhase phase = full.phases[n - 1];
    if (phase == SolvePhase::kIterations) continue;
    EXPECT_EQ(s.iterations, 0) << internal::ToString(phase);
    EXPECT_EQ(s.num_factorizations, 0);
    EXPECT_EQ(s.initial_objective, s.final_objective);
    if (phase == SolvePhase::kInitialRepair) {  // the start as it was
      EXPECT_EQ(s.initial_detours, 0);
      EXPECT_EQ(stopped.q.data(), problem.StraightLine().data());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, StopAtEveryCheck, testing::kEveryMethod,
                         testing::MethodName);

// A stop at the repair's first check leaves the start as it was; the
// repair's checks are one per zone and agent, so a stop after the first
// agent keeps that agent's detour and nothing else.
TEST(StopDuringRepair, KeepsTheDetoursMadeSoFar) {
  const Problem problem = testing::DetourProblem();
  const Trajectory start = problem.StraightLine();
  Trajectory repaired = start;
  ASSERT_EQ(internal::RepairInitialGuess(problem, &repaired), 1);
  for (int stop_at = 1; stop_at <= 3; ++stop_at) {
    SCOPED_TRACE(stop_at);
    StopCondition stop(StopCondition::Clock::now(),
                       std::numeric_limits<double>::infinity(), nullptr);
    CountedStop counted(stop_at);
    Trajectory q = start;
    const int detours = internal::RepairInitialGuess(problem, &q, &stop);
    EXPECT_EQ(static_cast<int>(counted.phases().size()), stop_at);
    if (stop_at == 1) {
      EXPECT_EQ(detours, 0);
      EXPECT_EQ(q.data(), start.data());
    } else {
      // Agent a (the only one crossing) was routed before the stop.
      EXPECT_EQ(detours, 1);
      EXPECT_EQ(q.data(), repaired.data());
    }
  }
}

// A warm-started solve stopped before its duals exist hands its state
// back unchanged: the next solve resumes exactly as this one would have.
TEST(StopDuringSetUp, KeepsTheWarmStartState) {
  Problem problem = testing::DetourProblem();
  Trajectory q = problem.StraightLine();
  SolverOptions options = FewIterations(SolverMethod::kAdmm);
  SolverState state;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary, &state);
  ASSERT_FALSE(state.empty());
  const SolverState before = state;
  Trajectory resumed = q;
  {
    CountedStop stop(1);
    Solve(options, &problem, &resumed, &summary, &state);
  }
  EXPECT_EQ(summary.status, SolverStatus::kUserStop);
  EXPECT_EQ(summary.iterations, 0);
  EXPECT_EQ(state.z, before.z);
  EXPECT_EQ(state.u, before.u);
  EXPECT_EQ(state.rho, before.rho);
  EXPECT_EQ(state.carry, before.carry);
}

// Solver::Setup is no solve: its structure and analysis are built whole
// even under a time limit already spent (the solve then stops at once and
// reports the set-up's analysis as its own).
TEST(StopDuringSetUp, SetupIsNotCutShortByTheLimit) {
  Problem problem = testing::DetourProblem();
  SolverOptions options = FewIterations(SolverMethod::kAdmm);
  options.time_limit_seconds = 1e-9;
  Solver solver;
  ASSERT_EQ(solver.Setup(options, &problem), "");
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  solver.Solve(&q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kTimeLimit);
  EXPECT_EQ(summary.iterations, 0);
  EXPECT_EQ(summary.num_analyses, 1);
}

}  // namespace
}  // namespace vigil

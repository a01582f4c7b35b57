// A stop raised while the solve sets itself up (the start's objective, the
// augmented Lagrangian's gradient scale) ends the solve without another
// objective evaluation, under either method, and the plan is complete.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <string>

#include "solver_test_problems.h"
#include "stop_plan_checks.h"
#include "support/solver_methods.h"

namespace vigil {
namespace {

// Path energy that counts its evaluations and raises a flag at the n-th.
class CountingEnergy : public testing::PathEnergy {
 public:
  CountingEnergy(std::atomic<bool>* flag, int flag_at)
      : testing::PathEnergy("energy", testing::StepResidual{}, 1.0),
        flag_(flag),
        flag_at_(flag_at) {}
  double Evaluate(const Trajectory& q, double* gradient,
                  const EvaluateOptions& options) const override {
    if (*flag_) ++after_flag_;
    if (++evaluations_ == flag_at_) *flag_ = true;
    return testing::PathEnergy::Evaluate(q, gradient, options);
  }
  int evaluations() const { return evaluations_; }
  int after_flag() const { return after_flag_; }

 private:
  std::atomic<bool>* flag_;
  int flag_at_;
  mutable int evaluations_ = 0, after_flag_ = 0;
};

struct StoppedRun {
  SolverSummary summary;
  int evaluations = 0, after_flag = 0;
  bool plan_is_start = false;
  double plan_objective = 0.0;  // evaluated after the solve
};

// Solves the detour problem with its path energy, the flag raised at the
// objective's flag_at-th evaluation (-1: never).
StoppedRun SolveWithFlagAt(SolverMethod method, int flag_at) {
  std::atomic<bool> flag{false};
  Problem problem = testing::DetourConstraints();
  auto term = std::make_unique<CountingEnergy>(&flag, flag_at);
  for (int a = 0; a < problem.num_agents(); ++a) {
    for (int j = 1; j <= problem.horizon(); ++j) {
      term->AddStencil({PositionRef{a, j - 1}, PositionRef{a, j}});
    }
  }
  const CountingEnergy* energy = term.get();
  problem.AddObjectiveTerm(std::move(term));
  SolverOptions options;
  options.method = method;
  options.route_around_zones = false;  // the start is the straight line
  options.stop_flag = &flag;
  Trajectory q = problem.StraightLine();
  const Trajectory start = q;
  StoppedRun run;
  Solve(options, &problem, &q, &run.summary);
  testing::ExpectCompletePlan(problem, q, run.summary);
  run.evaluations = energy->evaluations();
  run.after_flag = energy->after_flag();
  run.plan_is_start = q.data() == start.data();
  run.plan_objective = energy->Evaluate(q, nullptr, {});
  return run;
}

class StopInSetup : public ::testing::TestWithParam<SolverMethod> {};

// How many evaluations the set-up makes before the first iteration: those
// a flag at 1 .. set-up can interrupt.
int SetupEvaluations(SolverMethod method) {
  return method == SolverMethod::kAugmentedLagrangian ? 2 : 1;
}

// After the flag, only the returned plan's objective may be evaluated, and
// not even that when the plan is the start (the set-up evaluated it).
TEST_P(StopInSetup, NoEvaluationFollowsTheFlag) {
  const StoppedRun free = SolveWithFlagAt(GetParam(), -1);
  ASSERT_GT(free.evaluations, SetupEvaluations(GetParam()) + 1);
  for (int flag_at = 1; flag_at <= SetupEvaluations(GetParam()) + 1;
       ++flag_at) {
    SCOPED_TRACE("flag at evaluation " + std::to_string(flag_at));
    const StoppedRun run = SolveWithFlagAt(GetParam(), flag_at);
    EXPECT_EQ(run.summary.status, SolverStatus::kUserStop);
    const int final_objective = run.plan_is_start ? 0 : 1;
    EXPECT_EQ(run.after_flag, final_objective);
    EXPECT_EQ(run.evaluations, flag_at + final_objective);
    // The objective reported is the plan's.
    EXPECT_DOUBLE_EQ(run.summary.final_objective, run.plan_objective);
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, StopInSetup, testing::kEveryMethod,
                         testing::MethodName);

}  // namespace
}  // namespace vigil

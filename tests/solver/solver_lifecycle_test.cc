// vigil::Solver's lifecycle: Setup, Solve, UpdateOptions, WarmStart /
// ColdStart, AppendConstraints and the state accessors.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "support/patrol_problem.h"
#include "support/solver_methods.h"
#include "vigil/reach_set_constraint.h"
#include "vigil/scenario.h"
#include "vigil/solver.h"

namespace vigil {
namespace {

Scenario Zones() {
  return LoadScenario(std::string(VIGIL_SOURCE_DIR) +
                      "/bench/suite/problems/kinds/mixed-2d.yaml");
}

SolverOptions Short(const Scenario& s, int iterations = 15) {
  SolverOptions options = s.solver;
  options.max_iterations = iterations;
  return options;
}

TEST(SolverLifecycle, SolvingTwiceWithoutWarmStartEqualsTwoFreshSolves) {
  Scenario s = Zones();
  const Trajectory start = s.problem.StraightLine();
  Solver solver;
  ASSERT_EQ(solver.Setup(Short(s), &s.problem), "");
  Trajectory first = start, second = start;
  SolverSummary a, b;
  solver.Solve(&first, &a);
  solver.Solve(&second, &b);

  Scenario fresh = Zones();
  Trajectory alone = start;
  SolverSummary c;
  Solve(Short(fresh), &fresh.problem, &alone, &c);
  for (const auto* run : {&a, &b}) {
    EXPECT_EQ(run->status, c.status);
    EXPECT_EQ(run->iterations, c.iterations);
    EXPECT_EQ(run->final_objective, c.final_objective);
    EXPECT_EQ(run->warm_start_status, WarmStartStatus::kCold);
  }
  EXPECT_EQ(first.data(), alone.data());
  EXPECT_EQ(second.data(), alone.data());
}

// Every term of its constraints from the start (a box zone, no separation,
// whose terms come as agents near each other): every solve has the
// set-up's normal-matrix pattern, however far it moves.
Scenario FixedPattern() {
  return LoadScenario(std::string(VIGIL_SOURCE_DIR) +
                      "/bench/suite/problems/kinds/zone-box-2d.yaml");
}

class SolverLifecycleByMethod : public testing::EveryMethod {};

TEST_P(SolverLifecycleByMethod, SetupAnalysesOnceForSolvesOfTheSamePattern) {
  Scenario s = FixedPattern();
  SolverOptions options = Short(s, 3);
  options.method = GetParam();
  Solver solver;
  ASSERT_EQ(solver.Setup(options, &s.problem), "");
  Trajectory q = s.problem.StraightLine();
  SolverSummary first, second;
  solver.Solve(&q, &first);
  q = s.problem.StraightLine();
  solver.Solve(&q, &second);
  EXPECT_GE(first.num_analyses, 1);  // Setup's analysis is charged here
  EXPECT_EQ(second.num_analyses, 0);
}

INSTANTIATE_TEST_SUITE_P(Methods, SolverLifecycleByMethod,
                         testing::kEveryMethod, testing::MethodName);

TEST(SolverLifecycle, SetupRejectsInvalidOptions) {
  Scenario s = Zones();
  SolverOptions options = s.solver;
  options.max_iterations = 0;
  Solver solver;
  EXPECT_NE(solver.Setup(options, &s.problem), "");
  EXPECT_FALSE(solver.is_setup());
  Trajectory q = s.problem.StraightLine();
  SolverSummary summary;
  solver.Solve(&q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kInvalidInput);
}

TEST(SolverLifecycle, SolveWithoutSetupIsInvalidInput) {
  Scenario s = Zones();
  Solver solver;
  Trajectory q = s.problem.StraightLine();
  SolverSummary summary;
  solver.Solve(&q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kInvalidInput);
  EXPECT_NE(solver.UpdateOptions(s.solver), "");
  EXPECT_NE(solver.AppendConstraints(q), "");
}

TEST(SolverLifecycle, UpdateOptionsTakesLimitsAndTolerances) {
  Scenario s = Zones();
  Solver solver;
  ASSERT_EQ(solver.Setup(Short(s), &s.problem), "");
  SolverOptions options = solver.options();
  options.max_iterations = 4;
  options.primal_tolerance_abs *= 10.0;
  options.callbacks.push_back(
      [](const IterationSummary&) { return CallbackResult::kContinue; });
  ASSERT_EQ(solver.UpdateOptions(options), "");
  EXPECT_EQ(solver.options().max_iterations, 4);
  Trajectory q = s.problem.StraightLine();
  SolverSummary summary;
  solver.Solve(&q, &summary);
  EXPECT_EQ(summary.iterations, 4);
}

TEST(SolverLifecycle, UpdateOptionsRejectsWhatTheStructureDependsOn) {
  Scenario s = Zones();
  Solver solver;
  ASSERT_EQ(solver.Setup(Short(s), &s.problem), "");
  const SolverOptions before = solver.options();
  const std::vector<void (*)(SolverOptions*)> changes = {
      [](SolverOptions* o) {
        o->method = o->method == SolverMethod::kAdmm
                        ? SolverMethod::kAugmentedLagrangian
                        : SolverMethod::kAdmm;
      },
      [](SolverOptions* o) { o->presolve = !o->presolve; },
      [](SolverOptions* o) { o->num_threads += 1; },
      [](SolverOptions* o) { o->quasi_newton_memory += 2; },
      [](SolverOptions* o) { o->infeasibility_window += 10; },
      [](SolverOptions* o) { o->max_iterations = 0; },  // invalid
  };
  for (size_t i = 0; i < changes.size(); ++i) {
    SolverOptions changed = before;
    changes[i](&changed);
    EXPECT_NE(solver.UpdateOptions(changed), "") << i;
    EXPECT_EQ(solver.options().method, before.method) << i;
    EXPECT_EQ(solver.options().presolve, before.presolve) << i;
    EXPECT_EQ(solver.options().num_threads, before.num_threads) << i;
    EXPECT_EQ(solver.options().max_iterations, before.max_iterations) << i;
  }
}

TEST(SolverLifecycle, ColdStartCancelsAWarmStart) {
  Scenario s = Zones();
  Solver solver;
  ASSERT_EQ(solver.Setup(Short(s, 5), &s.problem), "");
  const Trajectory start = s.problem.StraightLine();
  Trajectory q = start;
  SolverSummary first, second;
  solver.Solve(&q, &first);
  solver.WarmStart(q, solver.state());
  solver.ColdStart();
  Trajectory again = start;
  solver.Solve(&again, &second);
  EXPECT_EQ(second.warm_start_status, WarmStartStatus::kCold);
  EXPECT_EQ(second.iterations, first.iterations);
  EXPECT_EQ(again.data(), q.data());
}

TEST(SolverLifecycle, TheStateAndLayoutDescribeTheProblem) {
  Scenario s = Zones();
  Solver solver;
  EXPECT_TRUE(solver.layout().empty());
  ASSERT_EQ(solver.Setup(Short(s, 3), &s.problem), "");
  EXPECT_TRUE(solver.state().empty());
  Trajectory q = s.problem.StraightLine();
  SolverSummary summary;
  solver.Solve(&q, &summary);
  const SolverState& state = solver.state();
  EXPECT_EQ(state.layout, solver.layout());
  EXPECT_EQ(static_cast<size_t>(state.num_rows()), state.z.size());
  EXPECT_EQ(state.rho.size(), static_cast<size_t>(s.problem.num_constraints()));
}

// Appended constraints get fresh rows (z = P(D(q)), 0 for a union's row,
// u = 0, the starting penalty); the others keep theirs, and the next solve
// resumes from the duals.
TEST(SolverLifecycle, AppendConstraintsExtendsTheState) {
  std::vector<ProtectedZone> zones;
  Problem problem = testing::PatrolProblem(&zones);
  Solver solver;
  ASSERT_EQ(solver.Setup(SolverOptions{}, &problem), "");
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  solver.Solve(&q, &summary);
  ASSERT_EQ(summary.status, SolverStatus::kConverged);
  const SolverState old = solver.state();
  problem.AddMeeting("m", 0, 1, {10, 10}, 0.9);
  const ReachSetConstraint& reach =
      AddReachSetConstraint(&problem, "r", 0, 0, 10, zones, 0.05);
  ASSERT_EQ(solver.AppendConstraints(q), "");

  const SolverState& state = solver.state();
  const size_t rows = old.z.size();
  ASSERT_EQ(state.layout.size(), old.layout.size() + 2);
  EXPECT_EQ(state.layout[old.layout.size()].rows, 1);  // a union
  EXPECT_EQ(state.layout.back().rows, reach.num_rows());
  ASSERT_EQ(state.z.size(), rows + 1 + reach.num_rows());
  ASSERT_EQ(state.u.size(), state.z.size());
  ASSERT_EQ(state.rho.size(), old.rho.size() + 2);
  EXPECT_TRUE(std::equal(old.z.begin(), old.z.end(), state.z.begin()));
  EXPECT_TRUE(std::equal(old.u.begin(), old.u.end(), state.u.begin()));
  EXPECT_TRUE(std::equal(old.rho.begin(), old.rho.end(), state.rho.begin()));
  EXPECT_EQ(state.z[rows], 0.0);  // the meeting's scalar row
  for (int k = 0; k < reach.num_rows(); ++k) {
    double x[4] = {q.at(0, 0)[0], q.at(0, 0)[1], q.at(0, 10)[0],
                   q.at(0, 10)[1]};
    double d = 0.0;
    reach.EvaluateTerm(k, x, &d, nullptr);
    EXPECT_DOUBLE_EQ(state.z[rows + 1 + k], std::max(d, reach.budget()));
  }
  for (size_t r = rows; r < state.u.size(); ++r) EXPECT_EQ(state.u[r], 0.0);
  EXPECT_GT(state.rho.back(), 0.0);
  EXPECT_TRUE(state.carry.empty());  // the problem changed: duals only

  solver.WarmStart(q, state);
  solver.Solve(&q, &summary);
  EXPECT_EQ(summary.warm_start_status, WarmStartStatus::kDualsOnly);
}

TEST(SolverLifecycle, AStateOfAnotherLayoutIsNotExtended) {
  std::vector<ProtectedZone> zones;
  Problem problem = testing::PatrolProblem(&zones);
  Solver solver;
  ASSERT_EQ(solver.Setup(SolverOptions{}, &problem), "");
  SolverState state;
  state.layout = {{"nothing", 2, 1, {}}};
  state.z = {1.0, 2.0};
  state.u = {0.0, 0.0};
  state.rho = {1.0};
  const Trajectory q = problem.StraightLine();
  solver.WarmStart(q, state);
  problem.AddMeeting("m", 0, 1, {10, 10}, 0.9);
  EXPECT_NE(solver.AppendConstraints(q), "");
}

}  // namespace
}  // namespace vigil

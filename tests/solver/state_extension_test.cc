// Solver::AppendConstraints extends the state by the new constraints' rows;
// their penalty follows the one rule a solve starts from (rho_0, with the
// objective's curvature), also when the state does not carry it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/admm_carry.h"
#include "support/path_energy.h"
#include "support/patrol_problem.h"
#include "vigil/solver.h"

namespace vigil {
namespace {

// The patrol problem with a stiff path energy: rho_0 is then set by the
// objective's curvature, not by initial_rho / L^2.
Problem Stiff() {
  std::vector<ProtectedZone> zones;
  Problem problem = testing::PatrolProblem(&zones);
  testing::AddPathEnergy(&problem, /*weight=*/50.0);
  return problem;
}

void AddEarlyMeeting(Problem* problem) {
  problem->AddMeeting("early", 0, 1, {4, 6}, 0.9);
}

class StateExtension : public ::testing::TestWithParam<SolverMethod> {
 protected:
  SolverOptions Options() const {
    SolverOptions options;
    options.method = GetParam();
    options.max_iterations = 2;
    options.initial_repair = false;  // both solves start from q itself
    return options;
  }
};

// The second append extends a state that no longer carries the starting
// penalty (the first append's problem change left duals only): its rows
// start from rho_0 of a new solve of the bigger problem from q.
TEST_P(StateExtension, AppendedRowsStartFromTheSolvesStartingPenalty) {
  Problem problem = Stiff();
  Solver solver;
  ASSERT_EQ(solver.Setup(Options(), &problem), "");
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  solver.Solve(&q, &summary);
  AddEarlyMeeting(&problem);
  ASSERT_EQ(solver.AppendConstraints(q), "");
  ASSERT_TRUE(solver.state().carry.empty());
  const std::vector<double> kept = solver.state().rho;
  problem.AddMeeting("late", 0, 1, {12, 14}, 0.9);
  ASSERT_EQ(solver.AppendConstraints(q), "");
  const std::vector<double>& rho = solver.state().rho;
  ASSERT_EQ(rho.size(), kept.size() + 1);
  EXPECT_TRUE(std::equal(kept.begin(), kept.end(), rho.begin()));

  Problem bigger = Stiff();
  AddEarlyMeeting(&bigger);
  bigger.AddMeeting("late", 0, 1, {12, 14}, 0.9);
  Solver fresh;
  ASSERT_EQ(fresh.Setup(Options(), &bigger), "");
  Trajectory start = q;
  fresh.Solve(&start, &summary);
  const double rho_0 = internal::CarriedStartingRho(fresh.state().carry);
  ASSERT_GT(rho_0, 0.0);
  EXPECT_DOUBLE_EQ(rho.back(), rho_0);
  // Not initial_rho / L^2 (L = 1 m here): the curvature, or the augmented
  // Lagrangian's scaling, sets it.
  EXPECT_GT(std::abs(std::log(rho_0 / Options().initial_rho)), 1.0);
}

TEST_P(StateExtension, ATrajectoryOfAnotherShapeIsRefused) {
  Problem problem = Stiff();
  Solver solver;
  ASSERT_EQ(solver.Setup(Options(), &problem), "");
  AddEarlyMeeting(&problem);
  EXPECT_NE(solver.AppendConstraints(Trajectory(2, 5, 2)), "");
}

INSTANTIATE_TEST_SUITE_P(Methods, StateExtension,
                         ::testing::Values(SolverMethod::kAdmm,
                                           SolverMethod::kAugmentedLagrangian));

}  // namespace
}  // namespace vigil

// Carrying the ADMM state over appended constraints: old rows kept, new
// rows as the solver starts its own, and the solver accepts the result.
#include "secure/solver_state_extension.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "solver/admm_constraints.h"
#include "vigil/reach_set_constraint.h"

namespace vigil {
namespace {

Problem Lanes(std::vector<ProtectedZone>* zones) {
  Problem problem(2, 20, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0), {}});
  problem.AddAgent(
      {"b", Eigen::Vector2d(0, 1.6), Eigen::Vector2d(10, 1.6), {}});
  const ConvexZone vault =
      ConvexZone::Box(Eigen::Vector2d(4, -3), Eigen::Vector2d(6, -2));
  problem.AddZone("vault", vault);
  *zones = {{"vault", vault}};
  return problem;
}

TEST(SolverStateExtension, KeepsOldRowsAndStartsNewOnesFresh) {
  std::vector<ProtectedZone> zones;
  Problem problem = Lanes(&zones);
  Trajectory q = problem.StraightLine();
  SolverState state;
  SolverSummary summary;
  Solve(SolverOptions{}, &problem, &q, &summary, &state);
  ASSERT_EQ(summary.status, SolverStatus::kConverged);
  const SolverState old = state;
  const int before = problem.num_constraints();
  problem.AddMeeting("m", 0, 1, {10, 10}, 0.9);
  const ReachSetConstraint& reach =
      AddReachSetConstraint(&problem, "r", 0, 0, 10, zones, 0.05);
  EXPECT_EQ(internal::AdmmRows(problem.constraint(before)), 1);  // a union
  EXPECT_EQ(internal::AdmmRows(reach), reach.num_rows());

  ASSERT_TRUE(internal::ExtendSolverState(problem, before, q, 0.3, &state));
  const size_t rows = old.z.size();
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
  EXPECT_EQ(state.rho.back(), 0.3);

  // The solver takes it as a warm start.
  Solve(SolverOptions{}, &problem, &q, &summary, &state);
  EXPECT_EQ(summary.warm_start, "used");
}

TEST(SolverStateExtension, AStateOfAnotherLayoutIsDropped) {
  std::vector<ProtectedZone> zones;
  Problem problem = Lanes(&zones);
  const Trajectory q = problem.StraightLine();
  SolverState state;
  state.z = {1.0, 2.0};
  state.u = {0.0, 0.0};
  state.rho = {1.0};
  EXPECT_FALSE(internal::ExtendSolverState(problem, problem.num_constraints(),
                                           q, 0.1, &state));
  EXPECT_TRUE(state.empty());
}

}  // namespace
}  // namespace vigil

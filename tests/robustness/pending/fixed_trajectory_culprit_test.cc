// Reproducer for finding R2 (/work/notes/findings.md): with every position
// fixed (T = 1, start and goal given) and the travel bound violated, the
// solve ends INFEASIBLE but names no constraint.  Kept out of the build
// until lib/solver/admm.cc fills infeasible_constraints there; then add
// `vigil_add_test(fixed_trajectory_culprit_test
// pending/fixed_trajectory_culprit_test.cc)` to
// tests/robustness/CMakeLists.txt.
#include <gtest/gtest.h>

#include <algorithm>

#include "vigil/solver.h"

namespace vigil {
namespace {

TEST(FixedTrajectory, InfeasibleNamesTheViolatedConstraint) {
  Problem problem(2, 1, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0), {}});
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  Solve(SolverOptions(), &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kInfeasible);
  const auto& names = summary.infeasible_constraints;
  EXPECT_NE(std::find(names.begin(), names.end(), "travel/a"), names.end());
}

}  // namespace
}  // namespace vigil

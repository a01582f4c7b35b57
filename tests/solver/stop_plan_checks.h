// What every stopped solve must return, whatever stopped it.
#ifndef VIGIL_TESTS_SOLVER_STOP_PLAN_CHECKS_H_
#define VIGIL_TESTS_SOLVER_STOP_PLAN_CHECKS_H_

#include <gtest/gtest.h>

#include "solver/q_step.h"
#include "vigil/vigil.h"

namespace vigil::testing {

// The returned plan is complete: finite, the problem's shape and fixed
// positions, and the summary's violation is the verifier's on it.
inline void ExpectCompletePlan(const Problem& problem, const Trajectory& q,
                               const SolverSummary& summary) {
  ASSERT_TRUE(q.SameShape(problem.NewTrajectory()));
  EXPECT_TRUE(internal::AllFinite(q.data()));
  EXPECT_TRUE(summary.IsSolutionUsable());
  EXPECT_EQ(summary.worst_violation, Verify(problem, q).worst);
  EXPECT_EQ(summary.constraints.size(),
            static_cast<size_t>(problem.num_constraints()));
  Trajectory fixed = q;
  problem.ApplyFixedPositions(&fixed);
  EXPECT_EQ(fixed.data(), q.data());
}

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_SOLVER_STOP_PLAN_CHECKS_H_

// The safeguarded augmented Lagrangian's outer rules on hand-made
// residuals: penalty growth, the multiplier safeguard, the inner tolerance
// sequence, and the iterate guard (best feasible, divergence).
#include "solver/safeguarded_penalty.h"

#include <gtest/gtest.h>

#include <vector>

#include "solver/iterate_guard.h"
#include "vigil/trajectory.h"

namespace vigil::internal {
namespace {

ConstraintResidual Residual(double primal, double tolerance) {
  ConstraintResidual r;
  r.primal = primal;
  r.primal_tolerance = tolerance;
  return r;
}

struct Case {
  std::vector<double> rho{1.0, 1.0, 1.0};
  std::vector<double> u{0.5, 0.5, 2.0, -4.0};  // rows 0 | 1 | 2 3
  std::vector<int> offsets{0, 1, 2, 4};
  std::vector<double> previous;
  PenaltyGrowthRule rule;
};

TEST(GrowPenalties, FirstCallOnlyRecordsTheInfeasibility) {
  Case t;
  const std::vector<ConstraintResidual> r = {
      Residual(1.0, 1e-3), Residual(1.0, 1e-3), Residual(1.0, 1e-3)};
  EXPECT_FALSE(
      GrowPenalties(t.rule, r, {}, t.offsets, &t.previous, &t.rho, &t.u));
  EXPECT_EQ(t.rho, (std::vector<double>{1.0, 1.0, 1.0}));
  EXPECT_EQ(t.previous, (std::vector<double>{1.0, 1.0, 1.0}));
}

TEST(GrowPenalties, GrowsOnlyWhereTheInfeasibilityDidNotFallByTau) {
  Case t;
  t.previous = {1.0, 1.0, 1.0};
  // c0 fell to 0.4 (< tau = 0.5): kept; c1 fell to 0.6: grows; c2 is within
  // its tolerance: kept.
  const std::vector<ConstraintResidual> r = {
      Residual(0.4, 1e-3), Residual(0.6, 1e-3), Residual(1e-4, 1e-3)};
  EXPECT_TRUE(
      GrowPenalties(t.rule, r, {}, t.offsets, &t.previous, &t.rho, &t.u));
  EXPECT_EQ(t.rho, (std::vector<double>{1.0, 10.0, 1.0}));
  // y = rho u is unchanged where rho grew.
  EXPECT_DOUBLE_EQ(t.u[1], 0.05);
  EXPECT_DOUBLE_EQ(t.u[0], 0.5);
  EXPECT_EQ(t.previous, (std::vector<double>{0.4, 0.6, 1e-4}));
}

TEST(GrowPenalties, NeverDecreasesAndStopsAtMaxRho) {
  Case t;
  t.rho = {5.0, 50.0, 1.0};
  t.rule.max_rho = 100.0;
  t.previous = {1.0, 1.0, 1.0};
  const std::vector<ConstraintResidual> r = {
      Residual(1e-6, 1e-3), Residual(2.0, 1e-3), Residual(0.1, 1e-3)};
  GrowPenalties(t.rule, r, {}, t.offsets, &t.previous, &t.rho, &t.u);
  EXPECT_EQ(t.rho, (std::vector<double>{5.0, 100.0, 1.0}));
  EXPECT_DOUBLE_EQ(t.u[1], 0.25);
}

TEST(GrowPenalties, GrowsWhereTheVerifierSeesAViolationTheRowsDoNot) {
  Case t;
  t.previous = {1e-4, 1e-4, 1e-4};
  const std::vector<ConstraintResidual> r = {
      Residual(1e-4, 1e-3), Residual(1e-4, 1e-3), Residual(1e-4, 1e-3)};
  const std::vector<double> violation = {0.0, 1e-3, 1e-7};
  GrowPenalties(t.rule, r, violation, t.offsets, &t.previous, &t.rho, &t.u);
  EXPECT_EQ(t.rho, (std::vector<double>{1.0, 10.0, 1.0}));
}

TEST(SafeguardMultipliers, ClipsTheUnscaledMultipliersToTheBox) {
  std::vector<double> u = {0.5, 3.0, -40.0, 1.0};
  const std::vector<int> offsets = {0, 2, 4};
  const std::vector<double> rho = {2.0, 0.5};
  // bound 4: |rho u| <= 4, i.e. |u| <= 2 on c0, |u| <= 8 on c1.
  EXPECT_EQ(SafeguardMultipliers(offsets, rho, 4.0, u), 2);
  EXPECT_EQ(u, (std::vector<double>{0.5, 2.0, -8.0, 1.0}));
  // Projection: idempotent.
  EXPECT_EQ(SafeguardMultipliers(offsets, rho, 4.0, u), 0);
  EXPECT_EQ(u, (std::vector<double>{0.5, 2.0, -8.0, 1.0}));
}

TEST(InnerTolerance, ShrinksGeometricallyDownToTheFinalTolerance) {
  EXPECT_DOUBLE_EQ(InnerTolerance(1, 0.1, 0.1, 1e-4), 0.1);
  EXPECT_DOUBLE_EQ(InnerTolerance(2, 0.1, 0.1, 1e-4), 0.01);
  EXPECT_DOUBLE_EQ(InnerTolerance(3, 0.1, 0.1, 1e-4), 1e-3);
  EXPECT_DOUBLE_EQ(InnerTolerance(4, 0.1, 0.1, 1e-4), 1e-4);
  EXPECT_DOUBLE_EQ(InnerTolerance(9, 0.1, 0.1, 1e-4), 1e-4);
}

Trajectory Filled(double value) {
  Trajectory q(1, 2, 2);
  for (double& x : q.data()) x = value;
  return q;
}

TEST(IterateGuard, KeepsTheBestFeasibleIterateByObjective) {
  IterateGuard guard(10.0, 3, 1e-6);
  guard.Start(Filled(0.0), 5.0, 0.3, 0.5);
  EXPECT_FALSE(guard.has_feasible());
  guard.Record(1, Filled(1.0), 4.0, 1e-7);  // feasible
  guard.Record(2, Filled(2.0), 3.0, 1e-3);  // lower, infeasible
  guard.Record(3, Filled(3.0), 4.5, 0.0);   // feasible, higher
  ASSERT_TRUE(guard.has_feasible());
  EXPECT_EQ(guard.best_feasible_iteration(), 1);
  EXPECT_DOUBLE_EQ(guard.best_feasible_objective(), 4.0);
  EXPECT_EQ(guard.best_feasible().data()[0], 1.0);
  EXPECT_EQ(guard.least_violated().data()[0], 3.0);
}

TEST(IterateGuard, DivergesAfterConsecutiveIterationsAboveTheBound) {
  IterateGuard guard(10.0, 3, 1e-6);
  guard.Start(Filled(0.0), 5.0, 0.3, 0.5);  // bound 10 * max(0.3, 0.5) = 5
  EXPECT_DOUBLE_EQ(guard.bound(), 5.0);
  EXPECT_FALSE(guard.Record(1, Filled(1.0), 1.0, 6.0));
  EXPECT_FALSE(guard.Record(2, Filled(1.0), 1.0, 6.0));
  EXPECT_FALSE(guard.Record(3, Filled(1.0), 1.0, 4.0));  // back inside
  EXPECT_FALSE(guard.Record(4, Filled(1.0), 1.0, 6.0));
  EXPECT_FALSE(guard.Record(5, Filled(1.0), 1.0, 6.0));
  EXPECT_TRUE(guard.Record(6, Filled(1.0), 1.0, 6.0));
}

TEST(IterateGuard, FactorZeroNeverDiverges) {
  IterateGuard guard(0.0, 1, 1e-6);
  guard.Start(Filled(0.0), 5.0, 0.3, 0.5);
  EXPECT_FALSE(guard.Record(1, Filled(1.0), 1.0, 1e9));
}

}  // namespace
}  // namespace vigil::internal

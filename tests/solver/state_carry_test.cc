// The parts of the solver state that a warm start carries: each part lists
// its fields once for Save and Restore, so that a restored part equals the
// saved one, and a state that lacks a field restores nothing.
#include "solver/state_carry.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "solver/admm_carry.h"
#include "solver/iterate_guard.h"
#include "vigil/solver.h"

namespace vigil::internal {
namespace {

Trajectory Line(double offset) {
  Trajectory q(2, 3, 2);
  for (size_t i = 0; i < q.data().size(); ++i) {
    q.data()[i] = offset + static_cast<double>(i);
  }
  return q;
}

// Started infeasible, then a feasible iterate, then one above the bound:
// every kept quantity differs from a new guard's.
IterateGuard UsedGuard() {
  IterateGuard guard(/*factor=*/10.0, /*iterations=*/3, /*tolerance=*/1e-3);
  guard.Start(Line(0.0), /*objective=*/5.0, /*violation=*/1.0, /*length=*/2.0);
  guard.Record(1, Line(1.0), 4.0, 5e-4);
  guard.Record(2, Line(2.0), 3.0, 50.0);
  return guard;
}

TEST(IterateGuardCarry, RestoredEqualsSaved) {
  const IterateGuard saved = UsedGuard();
  ASSERT_TRUE(saved.has_feasible());
  Carry carry;
  saved.Save(CarryWriter(&carry, "guard/"));
  IterateGuard restored(10.0, 3, 1e-3);
  ASSERT_FALSE(restored == saved);
  ASSERT_TRUE(restored.Restore(CarryReader(carry, "guard/"), Line(9.0)));
  EXPECT_TRUE(restored == saved);
  Carry again;
  restored.Save(CarryWriter(&again, "guard/"));
  EXPECT_EQ(again, carry);
  // The divergence count came along: both diverge at the same iterate.
  IterateGuard copy = saved;
  EXPECT_FALSE(copy.Record(3, Line(3.0), 3.0, 50.0));
  EXPECT_FALSE(restored.Record(3, Line(3.0), 3.0, 50.0));
  EXPECT_TRUE(copy.Record(4, Line(4.0), 3.0, 50.0));
  EXPECT_TRUE(restored.Record(4, Line(4.0), 3.0, 50.0));
}

TEST(IterateGuardCarry, WithoutAFeasibleIterate) {
  IterateGuard saved(10.0, 3, 1e-3);
  saved.Start(Line(0.0), 5.0, 1.0, 2.0);
  saved.Record(1, Line(1.0), 4.0, 0.5);
  Carry carry;
  saved.Save(CarryWriter(&carry, "guard/"));
  EXPECT_FALSE(carry.contains("guard/best_feasible"));
  IterateGuard restored(10.0, 3, 1e-3);
  ASSERT_TRUE(restored.Restore(CarryReader(carry, "guard/"), Line(9.0)));
  EXPECT_TRUE(restored == saved);
}

TEST(IterateGuardCarry, MissingFieldOrOtherShapeRestoresNothing) {
  Carry carry;
  UsedGuard().Save(CarryWriter(&carry, "guard/"));
  const IterateGuard fresh(10.0, 3, 1e-3);
  for (const auto& [name, values] : carry) {
    Carry lacking = carry;
    lacking.erase(name);
    IterateGuard guard = fresh;
    EXPECT_FALSE(guard.Restore(CarryReader(lacking, "guard/"), Line(0.0)))
        << name;
    EXPECT_TRUE(guard == fresh) << name;
  }
  IterateGuard guard = fresh;
  EXPECT_FALSE(
      guard.Restore(CarryReader(carry, "guard/"), Trajectory(3, 3, 2)));
  EXPECT_TRUE(guard == fresh);
}

// Every field set, none to its default.
AdmmCarry FullCarry(SolverMethod method) {
  AdmmCarry c;
  c.method = static_cast<int>(method);
  c.iteration = 2;
  c.iterate = {1.0, 2.0, 3.0};
  c.acceptable_count = 3;
  c.last_polish_iteration = 1;
  c.polish_failed = true;
  c.starting_rho = 0.25;
  c.damping = 1e-3;
  c.objective_gradient_norm = 4.0;
  c.penalty_gradient_norm = 5.0;
  c.previous_primal = {0.5, 0.125};
  c.previous_total_primal = 0.75;
  c.objective_history = {9.0, 8.0};
  c.primal_history = {1.0, 0.5};
  c.dual_history = {2.0, 1.5};
  c.rho_history = {0.25, 0.5};
  c.violation_history = {0.3, 0.2};
  c.gradient_scale = 7.0;
  c.length_scale = 11.0;
  c.previous_objective = 13.0;
  c.previous_infeasibility = {0.1, 0.2};
  return c;
}

TEST(AdmmCarry, RestoredEqualsSaved) {
  const AdmmCarry saved = FullCarry(SolverMethod::kAugmentedLagrangian);
  Carry carry;
  saved.Save(CarryWriter(&carry, AdmmCarry::kPrefix));
  AdmmCarry restored;
  ASSERT_TRUE(restored.Restore(CarryReader(carry, AdmmCarry::kPrefix)));
  EXPECT_TRUE(restored == saved);
  ASSERT_NE(CarriedIterate(carry), nullptr);
  EXPECT_EQ(*CarriedIterate(carry), saved.iterate);
}

// ADMM has no scales of its own: they are neither saved nor restored.
TEST(AdmmCarry, AdmmCarriesNoAugmentedLagrangianFields) {
  const AdmmCarry full = FullCarry(SolverMethod::kAdmm);
  Carry carry;
  full.Save(CarryWriter(&carry, AdmmCarry::kPrefix));
  EXPECT_FALSE(carry.contains("admm/gradient_scale"));
  AdmmCarry restored;
  ASSERT_TRUE(restored.Restore(CarryReader(carry, AdmmCarry::kPrefix)));
  AdmmCarry expected = full;
  expected.gradient_scale = expected.length_scale = 1.0;
  expected.previous_objective = 0.0;
  expected.previous_infeasibility.clear();
  EXPECT_TRUE(restored == expected);
}

TEST(AdmmCarry, MissingFieldOrShortHistoryRestoresNothing) {
  const AdmmCarry saved = FullCarry(SolverMethod::kAugmentedLagrangian);
  Carry carry;
  saved.Save(CarryWriter(&carry, AdmmCarry::kPrefix));
  for (const auto& [name, values] : carry) {
    Carry lacking = carry;
    lacking.erase(name);
    AdmmCarry restored;
    EXPECT_FALSE(restored.Restore(CarryReader(lacking, AdmmCarry::kPrefix)))
        << name;
    EXPECT_TRUE(restored == AdmmCarry()) << name;
  }
  carry["admm/history/rho"].pop_back();
  AdmmCarry restored;
  EXPECT_FALSE(restored.Restore(CarryReader(carry, AdmmCarry::kPrefix)));
}

}  // namespace
}  // namespace vigil::internal

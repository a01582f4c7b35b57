// The adaptive penalty rule (lib/solver/penalty.h, docs/algorithm.md
// "Penalty") on residuals given as plain numbers, so that every constant of
// the rule (check interval, halving ratio, growth factor, balance ratio,
// floor and clamp) decides at least one expectation below.
#include <gtest/gtest.h>

#include <vector>

#include "solver/penalty.h"
#include "support/small_problems.h"
#include "support/solver_structure.h"

namespace vigil::internal {
namespace {

ConstraintResidual Residual(double primal, double dual = 0.0) {
  ConstraintResidual r;
  r.primal = primal;
  r.dual = dual;
  r.primal_tolerance = 0.1;
  r.dual_tolerance = 0.1;
  return r;
}

// The rule as the default SolverOptions set it, applied to one structure.
class PenaltyRuleTest : public ::testing::Test {
 protected:
  PenaltyRuleTest() : problem_(testing::SeparableProblem()), s_(&problem_) {}

  int rows() const { return s_.rows->num_rows(); }

  // One call of `rule` at `iteration` with these per-constraint residuals
  // (total: their first, unless given) from rho = `start` each, u = 1.
  bool Check(PenaltyRule* rule, int iteration,
             const std::vector<ConstraintResidual>& residuals, double start,
             const std::vector<double>& violation = {},
             const ConstraintResidual* total = nullptr) {
    PenaltyRule::Measurement measured;
    measured.constraints = residuals;
    measured.total = total != nullptr ? *total : residuals[0];
    measured.violation = violation;
    rho_.assign(residuals.size(), start);
    u_.assign(rows(), 1.0);
    return rule->Update(iteration, measured, *s_.rows, rho_0_, &rho_, &u_);
  }

  Problem problem_;
  Structure s_;
  double rho_0_ = 0.1;
  std::vector<double> rho_, u_;
};

// The rule of the default SolverOptions (rho_tau 1.4, rho_mu 2, rho within
// [1e-6, 1e8]).
PenaltyRule DefaultRule(bool balancing = false) {
  SolverOptions options;
  options.residual_balancing = balancing;
  return PenaltyRule(PenaltyRule::FromSolverOptions(options));
}

TEST_F(PenaltyRuleTest, ActsEverySecondIterationOnly) {
  PenaltyRule rule = DefaultRule();
  const std::vector<ConstraintResidual> violated(4, Residual(1.0));
  EXPECT_FALSE(Check(&rule, 3, violated, 0.5));
  EXPECT_EQ(rho_, std::vector<double>(4, 0.5));
  EXPECT_TRUE(Check(&rule, 2, violated, 0.5));
  EXPECT_FALSE(Check(&rule, 5, violated, 0.5));
  EXPECT_TRUE(Check(&rule, 4, violated, 0.5));
}

// Second check, each constraint against its residual at the first:
//   c0 1 after 3 (shrank to a third: halving, kept),
//   c1 1 after 1.8 (to 0.56: not halving, raised by 1.4),
//   c2 within tolerance, feasible (lowered by 1.4),
//   c3 within tolerance, the verifier sees it violated (raised).
TEST_F(PenaltyRuleTest, RaisesWhereTheViolationDidNotHalve) {
  PenaltyRule rule = DefaultRule();
  Check(&rule, 2, {Residual(3.0), Residual(1.8), Residual(1.0), Residual(1.0)},
        0.5);
  EXPECT_EQ(rule.previous_primal(), (std::vector<double>{3.0, 1.8, 1.0, 1.0}));
  EXPECT_EQ(rule.previous_total_primal(), 3.0);
  EXPECT_TRUE(Check(
      &rule, 4, {Residual(1.0), Residual(1.0), Residual(0.05), Residual(0.05)},
      0.5, {0.0, 0.0, 0.0, 1e-3}));
  EXPECT_DOUBLE_EQ(rho_[0], 0.5);
  EXPECT_DOUBLE_EQ(rho_[1], 0.7);
  EXPECT_DOUBLE_EQ(rho_[2], 0.5 / 1.4);
  EXPECT_DOUBLE_EQ(rho_[3], 0.7);
  EXPECT_EQ(rule.previous_primal(),
            (std::vector<double>{1.0, 1.0, 0.05, 0.05}));
}

// Before the first check r_c' = 0: any violation is raised.  A residual at
// its tolerance counts as within it.
TEST_F(PenaltyRuleTest, FirstCheckRaisesEveryViolation) {
  PenaltyRule rule = DefaultRule();
  Check(&rule, 2, {Residual(0.15), Residual(0.1), Residual(0.2), Residual(0)},
        0.5);
  EXPECT_EQ(rho_, (std::vector<double>{0.7, 0.5 / 1.4, 0.7, 0.5 / 1.4}));
}

// A decrease stops at rho_0; rho stays within [1e-6, 1e8].
TEST_F(PenaltyRuleTest, FloorAndClamp) {
  PenaltyRule rule = DefaultRule();
  const std::vector<ConstraintResidual> satisfied(4, Residual(0.0));
  const std::vector<ConstraintResidual> violated(4, Residual(1.0));
  rho_0_ = 0.4;
  Check(&rule, 2, satisfied, 0.5);
  EXPECT_EQ(rho_, std::vector<double>(4, 0.4));
  EXPECT_FALSE(Check(&rule, 4, satisfied, 0.4));  // at the floor
  rho_0_ = 0.0;
  Check(&rule, 6, satisfied, 1.2e-6);
  EXPECT_EQ(rho_, std::vector<double>(4, 1e-6));
  Check(&rule, 8, violated, 9e7);
  EXPECT_EQ(rho_, std::vector<double>(4, 1e8));
  EXPECT_FALSE(Check(&rule, 10, violated, 1e8));
}

// u_c *= rho_old / rho_new on the rows of each changed constraint only.
TEST_F(PenaltyRuleTest, RescalesTheDualsOfChangedConstraints) {
  PenaltyRule rule = DefaultRule();
  Check(&rule, 2, {Residual(1.0), Residual(0.0), Residual(3.0), Residual(0)},
        0.5);
  Check(&rule, 4, {Residual(1.0), Residual(0.0), Residual(1.0), Residual(0)},
        0.5);  // c2 halves (kept); the others change
  for (int c = 0; c < 4; ++c) {
    for (int r = s_.rows->row_begin(c); r < s_.rows->row_end(c); ++r) {
      EXPECT_DOUBLE_EQ(rho_[c] * u_[r], 0.5) << c;
    }
  }
  EXPECT_EQ(u_[s_.rows->row_begin(2)], 1.0);
}

// Residual balancing on r / eps_pri against s / eps_dual (both 0.1 here):
//   c0 r/s = 2.5 (raised), c1 r/s = 1.5 (kept),
//   c2 s/r = 2.5 (lowered), c3 s/r = 1.5 (kept).
TEST_F(PenaltyRuleTest, ResidualBalancingComparesNormalisedResiduals) {
  PenaltyRule rule = DefaultRule(true);
  EXPECT_TRUE(Check(&rule, 2,
                    {Residual(2.5, 1.0), Residual(1.5, 1.0), Residual(1.0, 2.5),
                     Residual(1.0, 1.5)},
                    0.5));
  EXPECT_EQ(rho_, (std::vector<double>{0.7, 0.5, 0.5 / 1.4, 0.5}));
  // Within the primal tolerance but seen violated: raised whatever s is.
  Check(&rule, 4,
        {Residual(0.05, 1.0), Residual(0.05, 1.0), Residual(0), Residual(0)},
        0.5, {1e-3, 0.0, 0.0, 0.0});
  EXPECT_EQ(rho_, (std::vector<double>{0.7, 0.5 / 1.4, 0.5, 0.5}));
}

// per_constraint_rho = false: the totals decide for every constraint.
TEST_F(PenaltyRuleTest, SharedRhoFollowsTheTotals) {
  SolverOptions options;
  options.per_constraint_rho = false;
  PenaltyRule rule(PenaltyRule::FromSolverOptions(options));
  const ConstraintResidual total = Residual(1.0);
  Check(&rule, 2, std::vector<ConstraintResidual>(4, Residual(0.0)), 0.5, {},
        &total);
  EXPECT_EQ(rho_, std::vector<double>(4, 0.7));
  EXPECT_EQ(rule.previous_total_primal(), 1.0);
}

TEST_F(PenaltyRuleTest, FixedRhoChangesNothing) {
  SolverOptions options;
  options.adaptive_rho = false;
  PenaltyRule rule(PenaltyRule::FromSolverOptions(options));
  EXPECT_FALSE(
      Check(&rule, 2, std::vector<ConstraintResidual>(4, Residual(1)), 0.5));
  EXPECT_EQ(rho_, std::vector<double>(4, 0.5));
}

TEST(PenaltyRule, TakesItsOptionsFromTheSolverOptions) {
  SolverOptions options;
  options.adaptive_rho = false;
  options.rho_tau = 1.7;
  options.rho_mu = 3.0;
  options.residual_balancing = true;
  options.per_constraint_rho = false;
  options.min_rho = 1e-3;
  options.max_rho = 1e3;
  options.feasibility_tolerance = 1e-4;
  const PenaltyRule::Options rule = PenaltyRule::FromSolverOptions(options);
  EXPECT_FALSE(rule.adaptive);
  EXPECT_EQ(rule.growth, 1.7);
  EXPECT_EQ(rule.balance_ratio, 3.0);
  EXPECT_TRUE(rule.residual_balancing);
  EXPECT_FALSE(rule.per_constraint);
  EXPECT_EQ(rule.min_rho, 1e-3);
  EXPECT_EQ(rule.max_rho, 1e3);
  EXPECT_EQ(rule.feasibility_tolerance, 1e-4);
  EXPECT_EQ(rule.check_interval, 2);
  EXPECT_EQ(rule.halving_ratio, 0.5);
}

}  // namespace
}  // namespace vigil::internal

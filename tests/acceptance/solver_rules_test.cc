// Acceptance audit of issue 3: the solver's rules checked against the
// formulas docs/algorithm.md gives ("Penalty", "Stopping", "The q-step"),
// recomputed here independently from the stacked Jacobian.  These need
// lib/solver's internals: the public API does not expose one rule at a time.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "acceptance_problems.h"
#include "solver/penalty.h"
#include "solver/residuals.h"
#include "solver_structure.h"

namespace vigil::internal {
namespace {

using acceptance::MakeAgent;

// Separable constraints only (travel, bounds, zone), so that J~ = J.
Problem SeparableProblem() {
  Problem problem(2, 8, 0.7);
  problem.AddAgent(MakeAgent("a", {0, 0}, {4, 4}));
  problem.AddAgent(MakeAgent("b", {4, 0}, {0, 4}));
  problem.AddBounds("map", Eigen::Vector2d(-1, -1), Eigen::Vector2d(5, 5));
  problem.AddZone("box", ConvexZone::Box(Eigen::Vector2d(1.5, 1.5),
                                         Eigen::Vector2d(2.5, 2.5)));
  return problem;
}

double Norm(const std::vector<double>& v) {
  double sq = 0.0;
  for (const double x : v) sq += x * x;
  return std::sqrt(sq);
}

// docs/algorithm.md "Stopping" and step 4: r_c = w_c - z_c with tolerance
// eps_abs sqrt(m_c) + eps_rel max(|w_c|, |z_c|); s = |sum_c rho_c J_c^T
// (z_c - z_c_prev)| with tolerance eps_abs sqrt(n) + eps_rel |sum_c rho_c
// J_c^T u_c|.
TEST(AcceptanceResiduals, MatchTheDocumentedFormulas) {
  Problem problem = SeparableProblem();
  Structure s(&problem);
  const int m = s.rows->num_rows();
  ASSERT_EQ(m, s.jacobian->num_rows());  // separable: ADMM rows = D rows
  const int n = s.layout.num_variables();
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<double> z(m), z_prev(m), u(m);
  for (int r = 0; r < m; ++r) {
    z[r] = s.w[r] + noise(rng);
    z_prev[r] = z[r] + noise(rng);
    u[r] = noise(rng);
  }
  std::vector<double> rho;
  for (int c = 0; c < problem.num_constraints(); ++c) rho.push_back(0.3 + c);
  SolverOptions options;
  options.primal_tolerance_abs = 2e-5;
  options.primal_tolerance_rel = 3e-4;
  options.dual_tolerance_abs = 4e-5;
  options.dual_tolerance_rel = 5e-3;
  ResidualMeter meter;
  meter.Compute(*s.rows, s.values, s.w, n, z, z_prev, u, rho, options);

  double primal_sq = 0.0;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    double rc = 0.0, wc = 0.0, zc = 0.0;
    for (int r = s.rows->row_begin(c); r < s.rows->row_end(c); ++r) {
      rc += (s.w[r] - z[r]) * (s.w[r] - z[r]);
      wc += s.w[r] * s.w[r];
      zc += z[r] * z[r];
    }
    primal_sq += rc;
    const int mc = s.rows->row_end(c) - s.rows->row_begin(c);
    EXPECT_NEAR(meter.constraints()[c].primal, std::sqrt(rc), 1e-12) << c;
    EXPECT_NEAR(
        meter.constraints()[c].primal_tolerance,
        2e-5 * std::sqrt(mc) + 3e-4 * std::max(std::sqrt(wc), std::sqrt(zc)),
        1e-14)
        << c;
  }
  EXPECT_NEAR(meter.primal(), std::sqrt(primal_sq), 1e-12);
  std::vector<double> dz(m);
  for (int r = 0; r < m; ++r) dz[r] = z[r] - z_prev[r];
  const double dual = Norm(s.TransposeTimes(dz, rho));
  EXPECT_NEAR(meter.dual(), dual, 1e-12 * (1 + dual));
  const double scale = Norm(s.TransposeTimes(u, rho));
  EXPECT_NEAR(meter.dual_tolerance(), 4e-5 * std::sqrt(n) + 5e-3 * scale,
              1e-14);
  // Converged() is "every constraint within its own tolerance AND the
  // total dual within its tolerance".
  bool expected = meter.dual() <= meter.dual_tolerance();
  for (const ConstraintResidual& c : meter.constraints()) {
    expected &= c.primal <= c.primal_tolerance;
  }
  EXPECT_EQ(meter.Converged(), expected);
  EXPECT_FALSE(meter.Converged());  // the noise is far above tolerance
}

// Residuals with r_c chosen per constraint: constraint c's rows of z are
// w - offsets[c] on its first row.
struct PenaltyFixture {
  explicit PenaltyFixture(Problem* problem) : s(problem) {}
  // offsets: w - z on each constraint's first row (the primal residual);
  // moves: z - z_prev there (its dual residual is rho_c |J_c^T moves|).
  void Measure(const std::vector<double>& offsets,
               const std::vector<double>& moves = {}) {
    z = s.w;
    for (int c = 0; c < s.problem.num_constraints(); ++c) {
      z[s.rows->row_begin(c)] -= offsets[c];
    }
    z_prev = z;
    for (size_t c = 0; c < moves.size(); ++c) {
      z_prev[s.rows->row_begin(static_cast<int>(c))] -= moves[c];
    }
    meter.Compute(*s.rows, s.values, s.w, s.layout.num_variables(), z, z_prev,
                  u, rho, options);
  }
  Structure s;
  SolverOptions options;
  ResidualMeter meter;
  std::vector<double> z, z_prev, u, rho;
};

// docs/algorithm.md "Penalty": per constraint, every 2 iterations,
//   rho <- tau rho            r_c above tolerance, r_c > r_c' / 2
//   rho <- max(rho/tau, rho0) r_c within tolerance
//   unchanged                 violated but halving,
// clamped to [min_rho, max_rho]; u_c <- u_c rho_old / rho_new.
TEST(AcceptancePenalty, RuleDirectionRescalingAndPerBlockRho) {
  Problem problem = SeparableProblem();
  PenaltyFixture f(&problem);
  const int num_constraints = problem.num_constraints();
  ASSERT_GE(num_constraints, 4);  // travel a, travel b, map, box
  f.rho = {0.5, 0.5, 0.5, 0.5};
  f.u.assign(f.s.rows->num_rows(), 0.0);
  for (size_t r = 0; r < f.u.size(); ++r) f.u[r] = 0.01 * (1.0 + r % 7);
  // c0: violated, not halving (raise); c1: satisfied (lower); c2: violated
  // but halving (keep); c3: satisfied at the floor (keep).
  f.Measure({1.0, 0.0, 1.0, 0.0});
  std::vector<double> previous = {1.0, 1.0, 4.0, 1.0, 0.0};
  const double floor = 0.5;  // rho_0
  f.rho[3] = floor;
  std::vector<double> rho = f.rho;
  std::vector<double> u = f.u;
  // Odd iterations are not checks.
  EXPECT_FALSE(AdaptPenalty(f.options, f.meter, *f.s.rows, floor, {}, &rho, &u,
                            &previous, 3));
  EXPECT_EQ(rho, f.rho);
  EXPECT_TRUE(AdaptPenalty(f.options, f.meter, *f.s.rows, floor, {}, &rho, &u,
                           &previous, 4));
  const double tau = f.options.rho_tau;
  EXPECT_DOUBLE_EQ(rho[0], 0.5 * tau);
  EXPECT_DOUBLE_EQ(rho[1], std::max(0.5 / tau, floor));
  EXPECT_DOUBLE_EQ(rho[2], 0.5);
  EXPECT_DOUBLE_EQ(rho[3], floor);
  // The unscaled dual rho u is continuous across every change.
  for (int c = 0; c < num_constraints; ++c) {
    for (int r = f.s.rows->row_begin(c); r < f.s.rows->row_end(c); ++r) {
      const double y_c = c == 3 ? floor : f.rho[c];
      EXPECT_NEAR(rho[c] * u[r], y_c * f.u[r], 1e-15) << c;
    }
  }
  // The previous-check residuals are remembered.
  EXPECT_DOUBLE_EQ(previous[0], f.meter.constraints()[0].primal);

  // Below the floor a satisfied constraint decreases to rho_0 exactly.
  rho = {2.0, 2.0, 2.0, 2.0};
  u = f.u;
  previous = {1.0, 1.0, 1.0, 1.0, 1.0};
  f.Measure({0.0, 0.0, 0.0, 0.0});
  AdaptPenalty(f.options, f.meter, *f.s.rows, 1.9, {}, &rho, &u, &previous, 6);
  for (int c = 0; c < num_constraints; ++c) EXPECT_DOUBLE_EQ(rho[c], 1.9);

  // max_rho caps an increase.
  SolverOptions capped = f.options;
  capped.max_rho = 0.6;
  rho = {0.5, 0.5, 0.5, 0.5};
  u = f.u;
  previous = {1.0, 1.0, 1.0, 1.0, 1.0};
  f.Measure({1.0, 1.0, 1.0, 1.0});
  AdaptPenalty(capped, f.meter, *f.s.rows, 0.1, {}, &rho, &u, &previous, 2);
  for (int c = 0; c < num_constraints; ++c) EXPECT_DOUBLE_EQ(rho[c], 0.6);

  // After a failed polish a constraint within its ADMM tolerance that the
  // verifier sees violated is raised.
  rho = {0.5, 0.5, 0.5, 0.5};
  u = f.u;
  previous = {0.0, 0.0, 0.0, 0.0, 0.0};
  f.Measure({0.0, 0.0, 0.0, 0.0});
  const std::vector<double> violation = {1e-3, 0.0, 0.0, 0.0};
  AdaptPenalty(f.options, f.meter, *f.s.rows, 0.1, violation, &rho, &u,
               &previous, 2);
  EXPECT_DOUBLE_EQ(rho[0], 0.5 * tau);
  EXPECT_DOUBLE_EQ(rho[1], 0.5 / tau);

  // adaptive_rho = false changes nothing.
  SolverOptions fixed = f.options;
  fixed.adaptive_rho = false;
  rho = {0.5, 0.5, 0.5, 0.5};
  f.Measure({1.0, 0.0, 1.0, 0.0});
  EXPECT_FALSE(
      AdaptPenalty(fixed, f.meter, *f.s.rows, 0.1, {}, &rho, &u, &previous, 2));
  EXPECT_EQ(rho, std::vector<double>(4, 0.5));
}

// residual_balancing: per constraint, rho <- tau rho when r_c / eps_pri >
// mu s_c / eps_dual, rho <- max(rho / tau, rho0) when s_c / eps_dual >
// mu r_c / eps_pri, else unchanged; judged from the meter's own figures.
TEST(AcceptancePenalty, ResidualBalancingFollowsTheNormalisedResiduals) {
  Problem problem = SeparableProblem();
  PenaltyFixture f(&problem);
  f.options.residual_balancing = true;
  f.rho = {0.5, 0.5, 0.5, 0.5};
  f.u.assign(f.s.rows->num_rows(), 0.01);
  // c0: primal only (raise); c1: dual only (lower); c2: neither (keep);
  // c3: both, comparable (keep unless one dominates by mu).
  f.Measure({1.0, 0.0, 0.0, 1e-3}, {0.0, 1.0, 0.0, 1e-3});
  const auto& residuals = f.meter.constraints();
  ASSERT_GT(residuals[0].primal, 0.0);
  ASSERT_EQ(residuals[0].dual, 0.0);
  ASSERT_EQ(residuals[1].primal, 0.0);
  ASSERT_GT(residuals[1].dual, 0.0);
  std::vector<double> rho = f.rho, u = f.u;
  std::vector<double> previous(5, 1.0);
  const double floor = 0.1, tau = f.options.rho_tau, mu = f.options.rho_mu;
  EXPECT_TRUE(AdaptPenalty(f.options, f.meter, *f.s.rows, floor, {}, &rho, &u,
                           &previous, 2));
  for (int c = 0; c < 4; ++c) {
    const double r = residuals[c].primal / residuals[c].primal_tolerance;
    const double s = residuals[c].dual / residuals[c].dual_tolerance;
    const double expected = r > mu * s   ? 0.5 * tau
                            : s > mu * r ? std::max(0.5 / tau, floor)
                                         : 0.5;
    EXPECT_DOUBLE_EQ(rho[c], expected) << c << ": r " << r << ", s " << s;
  }
  EXPECT_DOUBLE_EQ(rho[0], 0.5 * tau);
  EXPECT_DOUBLE_EQ(rho[1], 0.5 / tau);
  EXPECT_DOUBLE_EQ(rho[2], 0.5);
  // rho u is continuous across the changes.
  for (int r = f.s.rows->row_begin(1); r < f.s.rows->row_end(1); ++r) {
    EXPECT_NEAR(rho[1] * u[r], 0.5 * f.u[r], 1e-15);
  }
}

// per_constraint_rho = false: one decision, made on the totals, for every
// block.
TEST(AcceptancePenalty, SharedRhoTakesOneDecisionOnTheTotals) {
  Problem problem = SeparableProblem();
  PenaltyFixture f(&problem);
  f.options.per_constraint_rho = false;
  f.rho = {0.5, 0.5, 0.5, 0.5};
  f.u.assign(f.s.rows->num_rows(), 0.01);
  f.Measure({1.0, 0.0, 0.0, 0.0});  // only c0 violated; the total is too
  std::vector<double> rho = f.rho, u = f.u;
  std::vector<double> previous = {1.0, 1.0, 1.0, 1.0, 1.0};
  AdaptPenalty(f.options, f.meter, *f.s.rows, 0.1, {}, &rho, &u, &previous, 2);
  for (int c = 0; c < 4; ++c) {
    EXPECT_DOUBLE_EQ(rho[c], 0.5 * f.options.rho_tau) << c;
  }
}

// The q-step (docs/algorithm.md "Acceptance"): a step is accepted only on
// an actual decrease of F, so every q-step ends at most where it started,
// and the damping it leaves is within [1e-12, 1e12].
TEST(AcceptanceQStep, AcceptedStepsDecreaseTheAugmentedLagrangian) {
  Problem problem = SeparableProblem();
  problem.AddMeeting("meet", 0, 1, StepWindow{3, 5}, 0.3);
  acceptance::AddInformation(&problem, {0, 0}, {4, 4});
  acceptance::AddPathEnergy(&problem);
  Structure s(&problem);
  NormalMatrix normal(*s.jacobian, s.layout);
  SparseCholesky cholesky;
  ASSERT_TRUE(cholesky.Analyze(normal.size(), normal.col_ptr().data(),
                               normal.row_index().data()));
  SolverOptions options;
  PhaseTimes times;
  QStepSolver solver(problem, s.layout, options, &times);
  solver.Bind(s.jacobian.get(), s.rows.get(), &normal, &cholesky);
  // F without the proximal term, which Run centres at its start.
  SolverOptions no_proximal = options;
  no_proximal.proximal_weight = 0.0;
  QStepSolver plain(problem, s.layout, no_proximal, &times);
  plain.Bind(s.jacobian.get(), s.rows.get(), &normal, &cholesky);
  std::vector<double> rho(problem.num_constraints(), 0.8);
  std::vector<double> u(s.rows->num_rows(), 0.0);
  Trajectory q = s.q;
  int accepted = 0;
  for (int k = 0; k < 5; ++k) {
    PointEvaluation start;
    plain.Evaluate(q, false, rho, u, &start);
    const QStepResult result = solver.Run(rho, u, &q);
    ASSERT_FALSE(result.numerical_failure) << result.message;
    PointEvaluation end;
    solver.Evaluate(q, false, rho, u, &end);  // proximal term included
    EXPECT_LE(end.total(), start.total()) << k;
    if (result.iterations > 0) {
      EXPECT_LT(end.total(), start.total()) << k;
    }
    EXPECT_LE(result.iterations, options.max_inner_iterations);
    EXPECT_GE(solver.damping(), 1e-12);
    EXPECT_LE(solver.damping(), 1e12);
    accepted += result.iterations;
    for (size_t r = 0; r < u.size(); ++r) u[r] += 0.05;  // a new q-step
  }
  EXPECT_GT(accepted, 0);
}

}  // namespace
}  // namespace vigil::internal

// The solver's residuals and q-step checked against the formulas
// docs/algorithm.md gives ("Stopping", "The q-step"), recomputed here
// independently from the stacked Jacobian.  These need lib/solver's
// internals: the public API does not expose one rule at a time.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "solver/residuals.h"
#include "support/small_problems.h"
#include "support/solver_structure.h"

namespace vigil::internal {
namespace {

using testing::SeparableProblem;

double Norm(const std::vector<double>& v) {
  double sq = 0.0;
  for (const double x : v) sq += x * x;
  return std::sqrt(sq);
}

// docs/algorithm.md "Stopping" and step 4: r_c = w_c - z_c with tolerance
// eps_abs sqrt(m_c) + eps_rel max(|w_c|, |z_c|); s = |sum_c rho_c J_c^T
// (z_c - z_c_prev)| with tolerance eps_abs sqrt(n) + eps_rel |sum_c rho_c
// J_c^T u_c|.
TEST(ResidualMeter, MatchesTheDocumentedFormulas) {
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

// The q-step (docs/algorithm.md "Acceptance"): a step is accepted only on
// an actual decrease of F, so every q-step ends at most where it started,
// and the damping it leaves is within [1e-12, 1e12].
TEST(QStep, AcceptedStepsDecreaseTheAugmentedLagrangian) {
  Problem problem = SeparableProblem();
  problem.AddMeeting("meet", 0, 1, StepWindow{3, 5}, 0.3);
  testing::AddInformation(&problem, {0, 0}, {4, 4});
  testing::AddPathEnergy(&problem);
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

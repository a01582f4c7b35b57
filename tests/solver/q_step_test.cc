// The q-step's augmented Lagrangian F = f + sum_c rho_c/2 dist(w_c + u_c)^2
// + sigma/2 |x - x_k|^2: its gradient against central differences of F.
#include "solver/q_step.h"

#include <gtest/gtest.h>

#include <random>

#include "solver/admm_constraints.h"
#include "solver/reachability.h"
#include "solver/stacked_jacobian.h"
#include "solver/variable_layout.h"
#include "vigil/vigil.h"

namespace vigil::internal {
namespace {

Problem SmallProblem() {
  Problem problem(2, 8, 0.7);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 4), {}});
  problem.AddAgent({"b", Eigen::Vector2d(4, 0), Eigen::Vector2d(0, 4), {}});
  problem.AddBounds("map", Eigen::Vector2d(-1, -1), Eigen::Vector2d(5, 5));
  problem.AddZone("box", ConvexZone::Box(Eigen::Vector2d(1.5, 1.5),
                                         Eigen::Vector2d(2.5, 2.5)));
  problem.AddMeeting("meet", 0, 1, StepWindow{3, 5}, 0.3);
  InformationOptions info;
  info.grid = MapGrid{Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 4), 1.0};
  problem.AddObjectiveTerm(std::make_unique<InformationObjective>(info));
  return problem;
}

TEST(QStep, GradientMatchesCentralDifferences) {
  Problem problem = SmallProblem();
  Trajectory q = problem.StraightLine();
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);
  for (double& x : q.data()) x += noise(rng);
  problem.ApplyFixedPositions(&q);
  for (int c = 0; c < problem.num_constraints(); ++c) {
    problem.mutable_constraint(c).UpdateTerms(q);
  }
  const VariableLayout layout(problem);
  std::vector<const StencilFunction*> functions;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    functions.push_back(&problem.constraint(c));
  }
  const StackedJacobian jacobian(functions, layout, 1);
  const Reachability reachability;
  const AdmmConstraints rows(problem, jacobian, reachability);
  NormalMatrix normal(jacobian, layout);
  SparseCholesky cholesky;
  SolverOptions options;
  options.proximal_weight = 0.3;
  PhaseTimes times;
  QStepSolver solver(problem, layout, options, &times);
  solver.Bind(&jacobian, &rows, &normal, &cholesky);
  std::vector<double> rho(problem.num_constraints());
  for (size_t c = 0; c < rho.size(); ++c) rho[c] = 0.5 + 0.7 * c;
  std::vector<double> u(rows.num_rows());
  for (double& x : u) x = 0.2 * noise(rng);
  // Some rows must be violated (else only f is checked).
  PointEvaluation at;
  solver.Evaluate(q, true, rho, u, &at);
  double violated = 0.0;
  for (const double e : at.residual) violated += e * e;
  ASSERT_GT(violated, 1e-4);
  const double h = 1e-6;
  std::vector<double> x(layout.num_variables());
  layout.Gather(q, x.data());
  PointEvaluation plus, minus;
  Trajectory shifted = q;
  for (int i = 0; i < layout.num_variables(); ++i) {
    std::vector<double> y = x;
    y[i] = x[i] + h;
    layout.Scatter(y.data(), &shifted);
    solver.Evaluate(shifted, false, rho, u, &plus);
    y[i] = x[i] - h;
    layout.Scatter(y.data(), &shifted);
    solver.Evaluate(shifted, false, rho, u, &minus);
    const double numeric = (plus.total() - minus.total()) / (2 * h);
    EXPECT_NEAR(at.gradient[i], numeric, 1e-5 * (1.0 + std::abs(numeric)))
        << "variable " << i;
  }
}

}  // namespace
}  // namespace vigil::internal

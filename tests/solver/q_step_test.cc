// The q-step's augmented Lagrangian F = f + sum_c rho_c/2 dist(w_c + u_c)^2
// + sigma/2 |x - x_k|^2: its gradient against central differences of F,
// and the q-step's model (the normal matrix) against the Hessian of F.
#include "solver/q_step.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <span>
#include <vector>

#include "solver/admm_constraints.h"
#include "solver/reachability.h"
#include "solver/stacked_jacobian.h"
#include "solver/structure_builder.h"
#include "solver/variable_layout.h"
#include "vigil/vigil.h"

namespace vigil::internal {
namespace {

Problem SmallProblem(bool with_objective = true) {
  Problem problem(2, 8, 0.7);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 4), {}});
  problem.AddAgent({"b", Eigen::Vector2d(4, 0), Eigen::Vector2d(0, 4), {}});
  problem.AddBounds("map", Eigen::Vector2d(-1, -1), Eigen::Vector2d(5, 5));
  problem.AddZone("box", ConvexZone::Box(Eigen::Vector2d(1.5, 1.5),
                                         Eigen::Vector2d(2.5, 2.5)));
  problem.AddMeeting("meet", 0, 1, StepWindow{3, 5}, 0.3);
  if (!with_objective) return problem;
  InformationOptions info;
  info.grid = MapGrid{Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 4), 1.0};
  problem.AddObjectiveTerm(std::make_unique<InformationObjective>(info));
  return problem;
}

// problem's straight line with Gaussian noise (fixed positions kept).
Trajectory Perturbed(const Problem& problem, unsigned seed, double sigma) {
  Trajectory q = problem.StraightLine();
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (double& x : q.data()) x += noise(rng);
  problem.ApplyFixedPositions(&q);
  return q;
}

// The structures a QStepSolver binds to, built for `problem` at q.
struct Bound {
  Bound(Problem* problem, const Trajectory& q, const SolverOptions& options)
      : layout(*problem),
        jacobian(Functions(problem, q), layout, 1),
        rows(*problem, jacobian, reachability),
        normal(jacobian, layout),
        solver(*problem, layout, options, &times) {
    solver.Bind(&jacobian, &rows, &normal, &cholesky);
  }
  static std::vector<const StencilFunction*> Functions(Problem* problem,
                                                       const Trajectory& q) {
    UpdateConstraintTerms(problem, q);
    return StackedFunctions(*problem);
  }
  Eigen::MatrixXd DenseBase() const {
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(normal.size(), normal.size());
    for (int c = 0; c < normal.size(); ++c) {
      for (int k = normal.col_ptr()[c]; k < normal.col_ptr()[c + 1]; ++k) {
        out(normal.row_index()[k], c) = normal.base_values()[k];
        out(c, normal.row_index()[k]) = normal.base_values()[k];
      }
    }
    return out;
  }
  // The Hessian of F at q by central differences of its gradient.
  Eigen::MatrixXd HessianOfF(const Trajectory& q, std::span<const double> rho,
                             std::span<const double> u) const {
    const int n = layout.num_variables();
    std::vector<double> x(n);
    layout.Gather(q, x.data());
    Eigen::MatrixXd hessian(n, n);
    const double h = 1e-6;
    Trajectory shifted = q;
    PointEvaluation plus, minus;
    for (int i = 0; i < n; ++i) {
      std::vector<double> y = x;
      y[i] = x[i] + h;
      layout.Scatter(y.data(), &shifted);
      solver.Evaluate(shifted, true, rho, u, &plus);
      y[i] = x[i] - h;
      layout.Scatter(y.data(), &shifted);
      solver.Evaluate(shifted, true, rho, u, &minus);
      for (int r = 0; r < n; ++r) {
        hessian(r, i) = (plus.gradient[r] - minus.gradient[r]) / (2 * h);
      }
    }
    return hessian;
  }

  PhaseTimes times;
  const VariableLayout layout;
  const StackedJacobian jacobian;
  const Reachability reachability;
  const AdmmConstraints rows;
  NormalMatrix normal;
  SparseCholesky cholesky;
  QStepSolver solver;
};

TEST(QStep, GradientMatchesCentralDifferences) {
  Problem problem = SmallProblem();
  const Trajectory q = Perturbed(problem, 7, 0.5);
  SolverOptions options;
  options.proximal_weight = 0.3;
  Bound bound(&problem, q, options);
  const VariableLayout& layout = bound.layout;
  const AdmmConstraints& rows = bound.rows;
  QStepSolver& solver = bound.solver;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);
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

// With linear constraints (a keep-in box violated along x only, the travel
// bounds weighted 0) and no objective, F is piecewise
// quadratic and its Hessian is exactly the q-step's model:
// sum_c rho_c J_c^T J_c over violated rows + sigma I.  Halving rho or
// sigma in the model fails here.
TEST(QStep, ModelEqualsTheHessianOfFForLinearConstraints) {
  Problem problem(2, 6, 0.7);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 2), {}});
  problem.AddAgent({"b", Eigen::Vector2d(3, 0), {}, {}});
  // Only x can be violated: the distance to the box is along one normal.
  problem.AddBounds("box", Eigen::Vector2d(0.5, -50), Eigen::Vector2d(2, 50));
  Trajectory q = problem.StraightLine();
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.7);
  for (double& x : q.data()) x += noise(rng);
  problem.ApplyFixedPositions(&q);
  SolverOptions options;
  options.proximal_weight = 0.3;
  Bound bound(&problem, q, options);
  // The travel bounds (balls) are left out of F: rho 0.
  std::vector<double> rho(problem.num_constraints(), 0.0);
  for (int c = 0; c < problem.num_constraints(); ++c) {
    if (problem.constraint(c).name() == "box") rho[c] = 2.5;
  }
  ASSERT_EQ(std::count(rho.begin(), rho.end(), 2.5), 1);
  std::vector<double> u(bound.rows.num_rows());
  for (double& x : u) x = 0.1 * noise(rng);
  ASSERT_TRUE(bound.solver.BuildModel(rho, u, q));
  const Eigen::MatrixXd model = bound.DenseBase();

  const int n = bound.layout.num_variables();
  const Eigen::MatrixXd hessian = bound.HessianOfF(q, rho, u);
  // Some rows violated, some not: both branches of the model are checked.
  const double penalty_part =
      (model - options.proximal_weight * Eigen::MatrixXd::Identity(n, n))
          .diagonal()
          .sum();
  ASSERT_GT(penalty_part, 1.0);
  ASSERT_LT((model.diagonal().array() == options.proximal_weight).count(), n);
  ASSERT_GT((model.diagonal().array() == options.proximal_weight).count(), 0);
  EXPECT_LE((model - hessian).cwiseAbs().maxCoeff(), 1e-6);
}

// The travel bounds are balls centred at 0: outside, the Hessian of
// rho/2 dist(v, B_R)^2 is rho ((1 - R/|v|) I + (R/|v|) n n^T).  With
// ball_tangential_curvature the model holds it exactly (F then has the
// model as its Hessian, with every segment too long); without, it keeps
// the normal part rho n n^T only and differs across the normals.
// Dropping the tangential part, or putting it on the normal, fails here.
TEST(QStep, ModelHoldsTheBallsTangentialCurvatureWhenAsked) {
  Problem problem(2, 6, 0.2);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 2), {}});
  problem.AddAgent({"b", Eigen::Vector2d(3, 0), {}, {}});
  Trajectory q = problem.StraightLine();
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.5);
  for (double& x : q.data()) x += noise(rng);
  problem.ApplyFixedPositions(&q);
  const auto max_error = [&](bool tangential) {
    SolverOptions options;
    options.ball_tangential_curvature = tangential;
    options.proximal_weight = 0.0;
    Bound bound(&problem, q, options);
    const std::vector<double> rho(problem.num_constraints(), 1.7);
    std::vector<double> u(bound.rows.num_rows());
    for (double& x : u) x = 0.01 * noise(rng);
    EXPECT_TRUE(bound.solver.BuildModel(rho, u, q));
    const Eigen::MatrixXd model = bound.DenseBase();
    const Eigen::MatrixXd hessian = bound.HessianOfF(q, rho, u);
    EXPECT_GT(hessian.norm(), 1.0);
    return (model - hessian).cwiseAbs().maxCoeff();
  };
  EXPECT_LE(max_error(true), 1e-5);
  EXPECT_GT(max_error(false), 0.1);
}

// With an objective the model adds exactly its curvature blocks
// (ObjectiveTerm::AddCurvature at the q-step's start) to the penalty part.
TEST(QStep, ModelAddsTheObjectivesCurvatureBlocks) {
  Problem problem = SmallProblem();
  const Trajectory q = Perturbed(problem, 5, 0.4);
  SolverOptions options;
  Bound bound(&problem, q, options);
  std::vector<double> rho(problem.num_constraints(), 1.5);
  const std::vector<double> u(bound.rows.num_rows(), 0.0);
  ASSERT_TRUE(bound.solver.BuildModel(rho, u, q));
  const Eigen::MatrixXd with_objective = bound.DenseBase();

  const int dim = bound.layout.dimension();
  std::vector<double> blocks(q.data().size() * dim, 0.0);
  problem.objective_term(0).AddCurvature(q, blocks.data(), EvaluateOptions());
  Eigen::MatrixXd curvature =
      Eigen::MatrixXd::Zero(with_objective.rows(), with_objective.cols());
  for (int p = 0; p < bound.layout.num_free_positions(); ++p) {
    const double* block =
        blocks.data() + bound.layout.trajectory_offset(p) * dim;
    for (int a = 0; a < dim; ++a) {
      for (int b = 0; b < dim; ++b) {
        curvature(p * dim + a, p * dim + b) =
            a <= b ? block[a * dim + b] : block[b * dim + a];
      }
    }
  }
  ASSERT_GT(curvature.cwiseAbs().maxCoeff(), 1e-6);
  // The same model without the objective: the penalty part and sigma I.
  Problem bare = SmallProblem(false);
  Bound plain(&bare, q, options);
  ASSERT_TRUE(plain.solver.BuildModel(rho, u, q));
  const Eigen::MatrixXd penalty = plain.DenseBase();
  ASSERT_GT(
      (penalty - options.proximal_weight *
                     Eigen::MatrixXd::Identity(penalty.rows(), penalty.cols()))
          .cwiseAbs()
          .maxCoeff(),
      1e-3);
  EXPECT_LE((with_objective - penalty - curvature).cwiseAbs().maxCoeff(),
            1e-12 * (1.0 + with_objective.cwiseAbs().maxCoeff()));
}

// max_inner_evaluations bounds the objective evaluations of a q-step (the
// curvature pass and every trial point); the q-step then says why it ended.
TEST(QStep, RunKeepsToTheEvaluationBudget) {
  for (const int memory : {0, 3}) {
    Problem problem = SmallProblem();
    Trajectory q = problem.StraightLine();
    SolverOptions options;
    options.max_inner_iterations = 50;
    options.max_inner_evaluations = 4;
    options.quasi_newton_memory = memory;
    Bound bound(&problem, q, options);
    ASSERT_TRUE(bound.cholesky.Analyze(bound.normal.size(),
                                       bound.normal.col_ptr().data(),
                                       bound.normal.row_index().data()));
    const std::vector<double> rho(problem.num_constraints(), 1.0);
    const std::vector<double> u(bound.rows.num_rows(), 0.0);
    int total = 0;
    for (int k = 0; k < 3; ++k) {
      const QStepResult result = bound.solver.Run(rho, u, &q);
      EXPECT_LE(result.objective_evaluations, 4);
      EXPECT_GE(result.objective_evaluations, 2);  // curvature and a trial
      EXPECT_FALSE(result.numerical_failure) << result.message;
      if (result.termination == QStepTermination::kEvaluationBudget) ++total;
    }
    EXPECT_GT(total, 0);  // 50 steps do not fit in 4 evaluations
    if (memory > 0) {
      EXPECT_GT(bound.solver.quasi_newton().num_stored(), 0);
    }
  }
}

}  // namespace
}  // namespace vigil::internal

// The solver's sparse structures against dense references: the stacked
// Jacobian against central finite differences of all D, the normal matrix
// against a dense J^T W J, and the CHOLMOD wrapper against Eigen's LDLT.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chrono>
#include <iostream>
#include <random>

#include "solver/normal_matrix.h"
#include "solver/sparse_cholesky.h"
#include "solver/stacked_jacobian.h"
#include "solver/structure_builder.h"
#include "solver/variable_layout.h"
#include "vigil/vigil.h"

namespace vigil::internal {
namespace {

// Every built-in constraint type on a small 2-D problem.
Problem MixedProblem() {
  Problem problem(2, 8, 0.7);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 4), {}});
  problem.AddAgent({"b", Eigen::Vector2d(4, 0), {}, 0.9});
  problem.AddAgent({"c", Eigen::Vector2d(2, -1), Eigen::Vector2d(2, 5), {}});
  problem.AddBounds("map", Eigen::Vector2d(-1, -2), Eigen::Vector2d(5, 6));
  problem.AddZone("box", ConvexZone::Box(Eigen::Vector2d(1.5, 1.5),
                                         Eigen::Vector2d(2.5, 2.5)));
  problem.AddWaypoint("visit", Eigen::Vector2d(3, 1), 0.2, StepWindow{2, 6});
  problem.AddMeeting("meet", 0, 1, StepWindow{3, 5}, 0.3);
  problem.AddSeparation("apart", 0.25);
  return problem;
}

Trajectory RandomTrajectory(const Problem& problem, unsigned seed) {
  Trajectory q = problem.StraightLine();
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.4);
  for (double& x : q.data()) x += noise(rng);
  problem.ApplyFixedPositions(&q);
  return q;
}

Eigen::MatrixXd DenseJacobian(const StackedJacobian& jacobian,
                              const StackedValues& values) {
  Eigen::MatrixXd dense =
      Eigen::MatrixXd::Zero(jacobian.num_rows(), jacobian.num_columns());
  for (int r = 0; r < jacobian.num_rows(); ++r) {
    for (int k = jacobian.row_ptr()[r]; k < jacobian.row_ptr()[r + 1]; ++k) {
      dense(r, jacobian.column_index()[k]) += values.jacobian[k];
    }
  }
  return dense;
}

TEST(StackedJacobian, MatchesCentralDifferencesOfAllConstraints) {
  Problem problem = MixedProblem();
  Trajectory q = RandomTrajectory(problem, 7);
  UpdateConstraintTerms(&problem, q);
  const VariableLayout layout(problem);
  const StackedJacobian jacobian(StackedFunctions(problem), layout, 1);
  StackedValues values;
  jacobian.Evaluate(q, true, &values);
  const Eigen::MatrixXd analytic = DenseJacobian(jacobian, values);

  std::vector<double> x(layout.num_variables());
  layout.Gather(q, x.data());
  const double h = 1e-6;
  Trajectory probe = q;
  StackedValues plus, minus;
  for (int i = 0; i < layout.num_variables(); ++i) {
    std::vector<double> xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    layout.Scatter(xp.data(), &probe);
    jacobian.Evaluate(probe, false, &plus);
    layout.Scatter(xm.data(), &probe);
    jacobian.Evaluate(probe, false, &minus);
    for (int r = 0; r < jacobian.num_rows(); ++r) {
      const double fd = (plus.d[r] - minus.d[r]) / (2 * h);
      EXPECT_NEAR(analytic(r, i), fd, 1e-5 * (1.0 + std::abs(fd)))
          << "row " << r << " column " << i;
    }
  }
}

TEST(StackedJacobian, FixedPositionsHaveNoColumnsAndRowsFollowFunctions) {
  const Problem problem = MixedProblem();
  const VariableLayout layout(problem);
  const StackedJacobian jacobian(StackedFunctions(problem), layout, 1);
  EXPECT_EQ(jacobian.num_columns(), problem.num_variables());
  int rows = 0;
  for (int f = 0; f < jacobian.num_functions(); ++f) {
    EXPECT_EQ(jacobian.function_row_begin(f), rows);
    rows += problem.constraint(f).num_rows();
  }
  EXPECT_EQ(jacobian.num_rows(), rows);
  for (const int c : jacobian.column_index()) {
    EXPECT_GE(c, 0);
    EXPECT_LT(c, problem.num_variables());
  }
}

TEST(StackedJacobian, ThreadCountDoesNotChangeValues) {
  Problem problem = MixedProblem();
  const Trajectory q = RandomTrajectory(problem, 11);
  const VariableLayout layout(problem);
  const StackedJacobian one(StackedFunctions(problem), layout, 1);
  const StackedJacobian four(StackedFunctions(problem), layout, 4);
  StackedValues a, b;
  one.Evaluate(q, true, &a);
  four.Evaluate(q, true, &b);
  EXPECT_EQ(a.d, b.d);
  EXPECT_EQ(a.jacobian, b.jacobian);
}

TEST(NormalMatrix, MatchesDenseWeightedProductPlusCurvature) {
  Problem problem = MixedProblem();
  const Trajectory q = RandomTrajectory(problem, 3);
  const VariableLayout layout(problem);
  const StackedJacobian jacobian(StackedFunctions(problem), layout, 1);
  StackedValues values;
  jacobian.Evaluate(q, true, &values);
  std::vector<double> weights(jacobian.num_terms());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uniform(0.0, 2.0);
  for (double& w : weights) w = uniform(rng);
  weights[0] = 0.0;
  const int dim = layout.dimension();
  std::vector<double> curvature(q.data().size() * dim);
  for (double& c : curvature) c = uniform(rng);

  NormalMatrix normal(jacobian, layout);
  normal.Assemble(jacobian, values, weights, curvature.data(), layout);

  const Eigen::MatrixXd j = DenseJacobian(jacobian, values);
  Eigen::VectorXd row_weights(jacobian.num_rows());
  for (int g = 0; g < jacobian.num_terms(); ++g) {
    const auto& term = jacobian.term(g);
    row_weights.segment(term.row_begin, term.rows).setConstant(weights[g]);
  }
  Eigen::MatrixXd expected = j.transpose() * row_weights.asDiagonal() * j;
  for (int p = 0; p < layout.num_free_positions(); ++p) {
    const double* block = curvature.data() + layout.trajectory_offset(p) * dim;
    for (int a = 0; a < dim; ++a) {
      for (int b = 0; b < dim; ++b) {
        // Upper triangle of the block, mirrored.
        const double v = a <= b ? block[a * dim + b] : block[b * dim + a];
        expected(p * dim + a, p * dim + b) += v;
      }
    }
  }
  Eigen::MatrixXd assembled =
      Eigen::MatrixXd::Zero(normal.size(), normal.size());
  for (int c = 0; c < normal.size(); ++c) {
    for (int k = normal.col_ptr()[c]; k < normal.col_ptr()[c + 1]; ++k) {
      const int r = normal.row_index()[k];
      EXPECT_LE(r, c);
      assembled(r, c) = normal.base_values()[k];
      assembled(c, r) = normal.base_values()[k];
    }
  }
  EXPECT_LE((assembled - expected).cwiseAbs().maxCoeff(), 1e-12);

  // MultiplyBase is the symmetric product; damping only touches the diagonal.
  Eigen::VectorXd x = Eigen::VectorXd::Random(normal.size());
  Eigen::VectorXd y(normal.size());
  normal.MultiplyBase(x.data(), y.data());
  EXPECT_LE((y - expected * x).cwiseAbs().maxCoeff(), 1e-12);
  normal.SetDamping(0.5, 1e-3, 0.25);
  for (int c = 0; c < normal.size(); ++c) {
    for (int k = normal.col_ptr()[c]; k < normal.col_ptr()[c + 1]; ++k) {
      const double base = normal.base_values()[k];
      const double want = normal.row_index()[k] == c
                              ? base + 0.5 * std::max(base, 1e-3) + 0.25
                              : base;
      EXPECT_DOUBLE_EQ(normal.values()[k], want);
    }
  }
}

// Upper-triangular CSC of a random sparse symmetric matrix.
struct UpperCsc {
  std::vector<int> col_ptr{0}, row_index;
  std::vector<double> values;
};

UpperCsc ToUpperCsc(const Eigen::MatrixXd& a) {
  UpperCsc out;
  for (int c = 0; c < a.cols(); ++c) {
    for (int r = 0; r <= c; ++r) {
      if (a(r, c) != 0.0 || r == c) {
        out.row_index.push_back(r);
        out.values.push_back(a(r, c));
      }
    }
    out.col_ptr.push_back(static_cast<int>(out.row_index.size()));
  }
  return out;
}

Eigen::MatrixXd RandomSparseSpd(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) b(i, (i + k * 7) % n) = uniform(rng);
  }
  return b.transpose() * b + 0.1 * Eigen::MatrixXd::Identity(n, n);
}

TEST(SparseCholesky, SolveMatchesDenseLdlt) {
  const int n = 60;
  const Eigen::MatrixXd a = RandomSparseSpd(n, 1);
  const UpperCsc csc = ToUpperCsc(a);
  SparseCholesky cholesky;
  ASSERT_TRUE(cholesky.Analyze(n, csc.col_ptr.data(), csc.row_index.data()));
  ASSERT_EQ(cholesky.Factorize(csc.values.data()),
            FactorizationResult::kSuccess);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  Eigen::VectorXd x(n);
  ASSERT_TRUE(cholesky.Solve(b.data(), x.data()));
  const Eigen::VectorXd expected = a.ldlt().solve(b);
  EXPECT_LE((x - expected).cwiseAbs().maxCoeff(),
            1e-10 * expected.cwiseAbs().maxCoeff());
}

TEST(SparseCholesky, RefactorizesWithNewValuesOnTheSamePattern) {
  const int n = 40;
  const Eigen::MatrixXd a = RandomSparseSpd(n, 2);
  UpperCsc csc = ToUpperCsc(a);
  SparseCholesky cholesky;
  ASSERT_TRUE(cholesky.Analyze(n, csc.col_ptr.data(), csc.row_index.data()));
  const Eigen::MatrixXd shifted = a + 3.0 * Eigen::MatrixXd::Identity(n, n);
  const UpperCsc csc2 = ToUpperCsc(shifted);
  ASSERT_EQ(csc2.row_index, csc.row_index);
  ASSERT_EQ(cholesky.Factorize(csc2.values.data()),
            FactorizationResult::kSuccess);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(n);
  Eigen::VectorXd x = b;
  ASSERT_TRUE(cholesky.Solve(x.data(), x.data()));  // aliasing allowed
  EXPECT_LE((shifted * x - b).norm(), 1e-10);
}

TEST(SparseCholesky, ReportsNotPositiveDefinite) {
  const int n = 30;
  Eigen::MatrixXd a = RandomSparseSpd(n, 3);
  a(17, 17) = -50.0;
  const UpperCsc csc = ToUpperCsc(a);
  SparseCholesky cholesky;
  ASSERT_TRUE(cholesky.Analyze(n, csc.col_ptr.data(), csc.row_index.data()));
  EXPECT_EQ(cholesky.Factorize(csc.values.data()),
            FactorizationResult::kNotPositiveDefinite);
  Eigen::VectorXd x(n);
  EXPECT_FALSE(cholesky.Solve(x.data(), x.data()));
}

TEST(SparseCholesky, FactorizeBeforeAnalyzeFails) {
  SparseCholesky cholesky;
  const double value = 1.0;
  EXPECT_EQ(cholesky.Factorize(&value), FactorizationResult::kFailure);
  EXPECT_FALSE(cholesky.last_error().empty());
}

}  // namespace
}  // namespace vigil::internal

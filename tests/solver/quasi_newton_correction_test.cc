// The compact limited-memory BFGS correction against dense references:
// the model product against BFGS applied pair by pair, Powell's damping,
// the memory limit, and the Woodbury solve against a dense solve.
#include "solver/quasi_newton_correction.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

namespace vigil::internal {
namespace {

constexpr int kN = 12;
constexpr int kDim = 2;  // block size of the curvature C

struct Fixture {
  Eigen::MatrixXd a, c, g;  // sparse model, its curvature blocks, f's Hessian
  std::mt19937 rng{11};

  Fixture() {
    std::normal_distribution<double> normal;
    Eigen::MatrixXd r(kN, kN);
    for (int i = 0; i < kN * kN; ++i) r.data()[i] = normal(rng);
    c = Eigen::MatrixXd::Zero(kN, kN);
    for (int p = 0; p < kN / kDim; ++p) {
      Eigen::MatrixXd b(kDim, kDim);
      for (int i = 0; i < kDim * kDim; ++i) b.data()[i] = normal(rng);
      c.block(p * kDim, p * kDim, kDim, kDim) = b * b.transpose();
    }
    a = c + 0.3 * Eigen::MatrixXd::Identity(kN, kN);
    a(0, 1) = a(1, 0) = 0.1;
    // f's Hessian: the blocks plus couplings they miss (positive).
    g = c + 0.05 * r * r.transpose();
  }
  Eigen::VectorXd Random() {
    std::normal_distribution<double> normal;
    Eigen::VectorXd v(kN);
    for (int i = 0; i < kN; ++i) v[i] = normal(rng);
    return v;
  }
  void Update(QuasiNewtonCorrection* qn) const {
    qn->Update(
        [this](const double* x, double* y) {
          Eigen::Map<Eigen::VectorXd>(y, kN) =
              a * Eigen::Map<const Eigen::VectorXd>(x, kN);
        },
        [this](const double* x, double* y) {
          Eigen::Map<Eigen::VectorXd>(y, kN) =
              c * Eigen::Map<const Eigen::VectorXd>(x, kN);
        });
  }
  // The model B as a dense matrix: columns A e_i + correction.
  Eigen::MatrixXd Model(const QuasiNewtonCorrection& qn) const {
    Eigen::MatrixXd b = a;
    for (int i = 0; i < kN; ++i) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(kN, i);
      qn.AddCorrection(e.data(), b.col(i).data());
    }
    return b;
  }
};

void AddPair(QuasiNewtonCorrection* qn, const Eigen::VectorXd& s,
             const Eigen::VectorXd& change) {
  qn->AddPair({s.data(), static_cast<size_t>(s.size())},
              {change.data(), static_cast<size_t>(change.size())});
}

// B <- B - B s s^T B / s^T B s + y y^T / s^T y.
Eigen::MatrixXd BfgsUpdate(const Eigen::MatrixXd& b, const Eigen::VectorXd& s,
                           const Eigen::VectorXd& y) {
  const Eigen::VectorXd bs = b * s;
  return b - bs * bs.transpose() / s.dot(bs) + y * y.transpose() / s.dot(y);
}

TEST(QuasiNewtonCorrection, CompactFormEqualsBfgsPairByPair) {
  Fixture f;
  QuasiNewtonCorrection qn(kN, 4);
  Eigen::MatrixXd dense = f.a;
  for (int k = 0; k < 4; ++k) {
    const Eigen::VectorXd s = f.Random();
    const Eigen::VectorXd change = f.g * s;  // s^T (G - C) s > 0: undamped
    AddPair(&qn, s, change);
    dense = BfgsUpdate(dense, s, f.a * s + (change - f.c * s));
  }
  f.Update(&qn);
  ASSERT_EQ(qn.num_used(), 4);
  EXPECT_LE((f.Model(qn) - dense).cwiseAbs().maxCoeff(),
            1e-10 * dense.cwiseAbs().maxCoeff());
}

TEST(QuasiNewtonCorrection, MemoryKeepsTheNewestPairs) {
  Fixture f;
  QuasiNewtonCorrection qn(kN, 2);
  std::vector<Eigen::VectorXd> steps;
  for (int k = 0; k < 5; ++k) {
    steps.push_back(f.Random());
    AddPair(&qn, steps.back(), f.g * steps.back());
  }
  f.Update(&qn);
  ASSERT_EQ(qn.num_stored(), 2);
  ASSERT_EQ(qn.num_used(), 2);
  Eigen::MatrixXd dense = f.a;
  for (int k = 3; k < 5; ++k) {
    const Eigen::VectorXd& s = steps[k];
    dense = BfgsUpdate(dense, s, f.a * s + (f.g - f.c) * s);
  }
  EXPECT_LE((f.Model(qn) - dense).cwiseAbs().maxCoeff(),
            1e-10 * dense.cwiseAbs().maxCoeff());
}

TEST(QuasiNewtonCorrection, PowellDampingKeepsCurvatureAlongTheStep) {
  Fixture f;
  QuasiNewtonCorrection qn(kN, 3);
  const Eigen::VectorXd s = f.Random();
  const Eigen::VectorXd change = f.c * s - 5.0 * f.a * s;  // negative
  AddPair(&qn, s, change);
  f.Update(&qn);
  ASSERT_EQ(qn.num_used(), 1);
  const Eigen::MatrixXd b = f.Model(qn);
  const double s_a_s = s.dot(f.a * s);
  // theta = 0.8 s^T A s / (5 s^T A s): s^T y = 0.2 s^T A s, and B s = y.
  const Eigen::VectorXd y = f.a * s + 0.16 * (change - f.c * s);
  EXPECT_NEAR(s.dot(b * s), 0.2 * s_a_s, 1e-12 * s_a_s);
  EXPECT_LE((b * s - y).cwiseAbs().maxCoeff(), 1e-10 * y.norm());
  // Still positive definite.
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(b)
                .eigenvalues()
                .minCoeff(),
            0.0);
}

TEST(QuasiNewtonCorrection, LeavesOutStepsTheBaseSeesNoCurvatureAlong) {
  Fixture f;
  f.a = f.c;  // positive semi-definite, flat on the first block
  f.a.block(0, 0, kDim, kDim).setZero();
  QuasiNewtonCorrection qn(kN, 3);
  const Eigen::VectorXd flat = Eigen::VectorXd::Unit(kN, 0);  // s^T A s = 0
  AddPair(&qn, flat, f.g * flat);
  AddPair(&qn, Eigen::VectorXd::Zero(kN), f.g * flat);  // not stored
  const Eigen::VectorXd s = f.Random();
  AddPair(&qn, s, f.g * s);
  f.Update(&qn);
  EXPECT_EQ(qn.num_stored(), 2);
  EXPECT_EQ(qn.num_used(), 1);
}

TEST(QuasiNewtonCorrection, WoodburySolveEqualsDenseSolve) {
  Fixture f;
  QuasiNewtonCorrection qn(kN, 5);
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd s = f.Random();
    AddPair(&qn, s, f.g * s);
  }
  f.Update(&qn);
  ASSERT_EQ(qn.num_used(), 5);
  // A_d = A + a diagonal damping, solved densely (the factorisation).
  Eigen::VectorXd damping(kN);
  for (int i = 0; i < kN; ++i) damping[i] = 0.01 * (i + 1);
  const Eigen::MatrixXd a_d = f.a + Eigen::MatrixXd(damping.asDiagonal());
  const Eigen::LLT<Eigen::MatrixXd> llt(a_d);
  ASSERT_TRUE(qn.PrepareSolve([&](double* x) {
    Eigen::Map<Eigen::VectorXd> v(x, kN);
    v = llt.solve(Eigen::VectorXd(v));
    return true;
  }));
  const Eigen::VectorXd b = f.Random();
  Eigen::VectorXd x = llt.solve(b);
  qn.CorrectSolve(x.data());
  const Eigen::MatrixXd model_d =
      f.Model(qn) + Eigen::MatrixXd(damping.asDiagonal());
  const Eigen::VectorXd expected = model_d.lu().solve(b);
  EXPECT_LE((x - expected).cwiseAbs().maxCoeff(),
            1e-9 * expected.cwiseAbs().maxCoeff());
}

TEST(QuasiNewtonCorrection, NoPairsMeansTheSparseModel) {
  Fixture f;
  QuasiNewtonCorrection qn(kN, 3);
  f.Update(&qn);
  EXPECT_EQ(qn.num_used(), 0);
  EXPECT_EQ(f.Model(qn), f.a);
  ASSERT_TRUE(qn.PrepareSolve([](double*) { return false; }));  // no solves
  const Eigen::VectorXd b = f.Random();
  Eigen::VectorXd x = b;
  qn.CorrectSolve(x.data());
  EXPECT_EQ(x, b);
}

}  // namespace
}  // namespace vigil::internal

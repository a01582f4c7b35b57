#include "solver/quasi_newton_correction.h"

#include <algorithm>
#include <cmath>

namespace vigil::internal {
namespace {

// Powell's damping keeps s^T y >= kPowellFraction s^T A s.
constexpr double kPowellFraction = 0.2;

using ConstVectorMap = Eigen::Map<const Eigen::VectorXd>;
using VectorMap = Eigen::Map<Eigen::VectorXd>;

}  // namespace

QuasiNewtonCorrection::QuasiNewtonCorrection(int n, int memory)
    : n_(n),
      memory_(memory),
      steps_(n, memory),
      gradient_changes_(n, memory),
      used_steps_(n, memory),
      a_steps_(n, memory),
      secants_(n, memory),
      v_(n, 2 * memory),
      c_s_(n),
      t_(2 * memory),
      z_(2 * memory) {}

void QuasiNewtonCorrection::Clear() {
  stored_ = 0;
  newest_ = -1;
  used_ = 0;
  solve_ready_ = false;
}

int QuasiNewtonCorrection::Column(int age) const {
  return (newest_ - (stored_ - 1) + age + memory_) % memory_;
}

void QuasiNewtonCorrection::AddPair(std::span<const double> step,
                                    std::span<const double> gradient_change) {
  if (memory_ == 0) return;
  const ConstVectorMap s(step.data(), n_);
  const ConstVectorMap g(gradient_change.data(), n_);
  if (!s.allFinite() || !g.allFinite() || s.squaredNorm() == 0.0) return;
  newest_ = (newest_ + 1) % memory_;
  stored_ = std::min(stored_ + 1, memory_);
  steps_.col(newest_) = s;
  gradient_changes_.col(newest_) = g;
}

void QuasiNewtonCorrection::Update(const Product& base,
                                   const Product& curvature) {
  used_ = 0;
  solve_ready_ = false;
  for (int age = 0; age < stored_; ++age) {
    const int col = Column(age);
    const auto s = steps_.col(col);
    auto a_s = a_steps_.col(used_);
    base(s.data(), a_s.data());
    curvature(s.data(), c_s_.data());
    const double s_a_s = s.dot(a_s);
    if (!(s_a_s > 0.0) || !std::isfinite(s_a_s)) continue;
    c_s_ = gradient_changes_.col(col) - c_s_;  // what A misses of f
    const double s_missed = s.dot(c_s_);
    const double theta = s_missed >= -(1.0 - kPowellFraction) * s_a_s
                             ? 1.0
                             : -(1.0 - kPowellFraction) * s_a_s / s_missed;
    used_steps_.col(used_) = s;
    secants_.col(used_) = a_s + theta * c_s_;
    ++used_;
  }
  if (used_ == 0) return;
  const int k = used_;
  const auto s = used_steps_.leftCols(k);
  const Eigen::MatrixXd s_y = s.transpose() * secants_.leftCols(k);
  const Eigen::MatrixXd s_a_s = s.transpose() * a_steps_.leftCols(k);
  m_.resize(2 * k, 2 * k);
  m_.topLeftCorner(k, k) = 0.5 * (s_a_s + s_a_s.transpose());
  m_.topRightCorner(k, k) = s_y.triangularView<Eigen::StrictlyLower>();
  m_.bottomLeftCorner(k, k) = m_.topRightCorner(k, k).transpose();
  m_.bottomRightCorner(k, k) = (-s_y.diagonal()).asDiagonal();
  m_lu_.compute(m_);
  if (!m_lu_.isInvertible()) used_ = 0;
}

void QuasiNewtonCorrection::AddCorrection(const double* x, double* y) const {
  if (used_ == 0) return;
  const int k = used_;
  const ConstVectorMap xv(x, n_);
  VectorMap yv(y, n_);
  t_.head(k).noalias() = a_steps_.leftCols(k).transpose() * xv;
  t_.segment(k, k).noalias() = secants_.leftCols(k).transpose() * xv;
  z_.head(2 * k) = m_lu_.solve(t_.head(2 * k));
  yv.noalias() -= a_steps_.leftCols(k) * z_.head(k);
  yv.noalias() -= secants_.leftCols(k) * z_.segment(k, k);
}

bool QuasiNewtonCorrection::PrepareSolve(const Solve& solve) {
  solve_ready_ = false;
  if (used_ == 0) return true;
  const int k = used_;
  v_.leftCols(k) = a_steps_.leftCols(k);
  v_.middleCols(k, k) = secants_.leftCols(k);
  for (int j = 0; j < 2 * k; ++j) {
    if (!solve(v_.col(j).data())) return false;
  }
  Eigen::MatrixXd capacitance = m_;
  capacitance.topRows(k).noalias() -=
      a_steps_.leftCols(k).transpose() * v_.leftCols(2 * k);
  capacitance.bottomRows(k).noalias() -=
      secants_.leftCols(k).transpose() * v_.leftCols(2 * k);
  k_lu_.compute(capacitance);
  solve_ready_ = k_lu_.isInvertible() && capacitance.allFinite();
  return solve_ready_;
}

void QuasiNewtonCorrection::CorrectSolve(double* x) const {
  if (!solve_ready_) return;
  const int k = used_;
  VectorMap xv(x, n_);
  t_.head(k).noalias() = a_steps_.leftCols(k).transpose() * xv;
  t_.segment(k, k).noalias() = secants_.leftCols(k).transpose() * xv;
  z_.head(2 * k) = k_lu_.solve(t_.head(2 * k));
  xv.noalias() += v_.leftCols(2 * k) * z_.head(2 * k);
}

}  // namespace vigil::internal

// Shared checks for the constraint tests: finite-difference Jacobians and
// random inputs.
#ifndef VIGIL_TESTS_CONSTRAINTS_CONSTRAINT_TEST_UTIL_H_
#define VIGIL_TESTS_CONSTRAINTS_CONSTRAINT_TEST_UTIL_H_

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "vigil/constraint.h"

namespace vigil::testing {

inline int StencilInputs(const StencilFunction& f, int t) {
  return static_cast<int>(f.term_stencil(t).size()) * f.dimension();
}

// Value of term t at x.
inline std::vector<double> TermValue(const StencilFunction& f, int t,
                                     const std::vector<double>& x) {
  std::vector<double> d(f.term_rows(t));
  f.EvaluateTerm(t, x.data(), d.data(), nullptr);
  return d;
}

// Central-difference Jacobian (row-major rows x inputs) with step h.
inline std::vector<double> FiniteDifferenceJacobian(
    const StencilFunction& f, int t, const std::vector<double>& x, double h) {
  const int rows = f.term_rows(t), inputs = StencilInputs(f, t);
  std::vector<double> jacobian(static_cast<size_t>(rows) * inputs);
  std::vector<double> xp = x, xm = x;
  for (int i = 0; i < inputs; ++i) {
    xp[i] = x[i] + h;
    xm[i] = x[i] - h;
    const std::vector<double> dp = TermValue(f, t, xp);
    const std::vector<double> dm = TermValue(f, t, xm);
    for (int r = 0; r < rows; ++r) {
      jacobian[r * inputs + i] = (dp[r] - dm[r]) / (2.0 * h);
    }
    xp[i] = xm[i] = x[i];
  }
  return jacobian;
}

struct JacobianComparison {
  bool smooth = true;      // finite differences agree at two step sizes
  double max_error = 0.0;  // largest |analytic - finite difference|
};

// Compares term t's analytic Jacobian with central differences.  A point
// near a kink (where the two step sizes disagree) is reported as not smooth
// so that callers can skip it, and count how many they skipped.
inline JacobianComparison CompareJacobian(const StencilFunction& f, int t,
                                          const std::vector<double>& x) {
  const int rows = f.term_rows(t), inputs = StencilInputs(f, t);
  std::vector<double> d(rows), jacobian(static_cast<size_t>(rows) * inputs);
  f.EvaluateTerm(t, x.data(), d.data(), jacobian.data());
  const std::vector<double> value = TermValue(f, t, x);
  JacobianComparison out;
  for (int r = 0; r < rows; ++r) {
    if (d[r] != value[r]) out.max_error = INFINITY;  // values must agree
  }
  const std::vector<double> fd = FiniteDifferenceJacobian(f, t, x, 1e-6);
  const std::vector<double> fd2 = FiniteDifferenceJacobian(f, t, x, 2e-6);
  for (size_t i = 0; i < fd.size(); ++i) {
    if (!std::isfinite(jacobian[i])) out.max_error = INFINITY;
    if (std::abs(fd[i] - fd2[i]) > 1e-6) out.smooth = false;
    out.max_error = std::max(out.max_error, std::abs(jacobian[i] - fd[i]));
  }
  return out;
}

inline std::vector<double> RandomVector(std::mt19937& rng, int size, double lo,
                                        double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> v(size);
  for (double& x : v) x = u(rng);
  return v;
}

inline double Distance(const std::vector<double>& a,
                       const std::vector<double>& b) {
  double s = 0.0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_CONSTRAINTS_CONSTRAINT_TEST_UTIL_H_

// The test kit's Jacobian and projection checks.
#include "vigil/testing/constraint_checks.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace vigil::testing {
namespace {

using Vector = std::vector<double>;

// Term t's stencil positions in q, packed.
Vector StencilOf(const StencilFunction& f, int t, const Trajectory& q) {
  Vector x;
  for (const PositionRef& p : f.term_stencil(t)) {
    if (p.agent < 0 || p.agent >= q.num_agents() || p.step < 0 ||
        p.step > q.horizon()) {
      throw std::invalid_argument("term " + std::to_string(t) +
                                  " reads a position outside the trajectory");
    }
    x.insert(x.end(), q.at(p.agent, p.step),
             q.at(p.agent, p.step) + f.dimension());
  }
  return x;
}

void CheckShape(const StencilFunction& f, const Trajectory& q) {
  if (q.dimension() != f.dimension()) {
    throw std::invalid_argument(
        "trajectory dimension " + std::to_string(q.dimension()) +
        " differs from the function's " + std::to_string(f.dimension()));
  }
}

Vector Values(const StencilFunction& f, int t, const Vector& x) {
  Vector d(f.term_rows(t));
  f.EvaluateTerm(t, x.data(), d.data(), nullptr);
  return d;
}

// D(q), all terms stacked.
Vector StackedValues(const StencilFunction& f, const Trajectory& q) {
  Vector d(f.num_rows());
  for (int t = 0; t < f.num_terms(); ++t) {
    const Vector x = StencilOf(f, t, q);
    f.EvaluateTerm(t, x.data(), d.data() + f.row_offset(t), nullptr);
  }
  return d;
}

// Column i of term t's Jacobian by central differences with step h.
Vector CentralColumn(const StencilFunction& f, int t, Vector x, int i,
                     double h) {
  const double xi = x[i];
  x[i] = xi + h;
  const Vector plus = Values(f, t, x);
  x[i] = xi - h;
  const Vector minus = Values(f, t, x);
  Vector column(plus.size());
  for (size_t r = 0; r < plus.size(); ++r) {
    column[r] = (plus[r] - minus[r]) / (2.0 * h);
  }
  return column;
}

bool Close(double value, double reference, double tolerance) {
  return std::abs(value - reference) <=
         tolerance * std::max(1.0, std::abs(reference));
}

double Distance(const Vector& a, const Vector& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum);
}

// Records the first failure.
void Fail(CheckResult* result, const std::string& what) {
  if (result->passed) result->failure = what;
  result->passed = false;
}

// Term t at stencil x: values with and without the Jacobian, and every
// Jacobian entry against central differences.
void CheckTermAt(const StencilFunction& f, int t, const Vector& x,
                 const CheckOptions& options, CheckResult* result) {
  const int rows = f.term_rows(t), inputs = static_cast<int>(x.size());
  Vector d(rows), jacobian(static_cast<size_t>(rows) * inputs);
  f.EvaluateTerm(t, x.data(), d.data(), jacobian.data());
  if (d != Values(f, t, x)) {
    Fail(result, "term " + std::to_string(t) +
                     ": values differ when the Jacobian is asked for");
  }
  for (int i = 0; i < inputs; ++i) {
    const Vector fd = CentralColumn(f, t, x, i, options.step);
    const Vector fd2 = CentralColumn(f, t, x, i, 2.0 * options.step);
    for (int r = 0; r < rows; ++r) {
      if (!Close(fd[r], fd2[r], options.tolerance)) {
        ++result->skipped;
        continue;
      }
      ++result->checked;
      const double analytic = jacobian[static_cast<size_t>(r) * inputs + i];
      if (!Close(analytic, fd[r], options.tolerance)) {
        std::ostringstream what;
        what << "term " << t << " row " << r << " input " << i << ": Jacobian "
             << analytic << ", central difference " << fd[r];
        Fail(result, what.str());
      }
    }
  }
}

Vector Perturbed(const Vector& v, double spread, std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, spread);
  Vector out = v;
  for (double& x : out) x += noise(*rng);
  return out;
}

Vector Projected(const Constraint& c, const Vector& v) {
  Vector z(v.size());
  c.Project(v.data(), z.data());
  return z;
}

// P(v) is a fixed point of P, and no sampled member of Z is nearer to v.
void CheckProjectionAt(const Constraint& c, const Vector& v,
                       const std::vector<Vector>& members,
                       const CheckOptions& options, CheckResult* result) {
  const Vector z = Projected(c, v);
  const Vector zz = Projected(c, z);
  ++result->checked;
  for (size_t i = 0; i < z.size(); ++i) {
    if (!Close(zz[i], z[i], options.tolerance)) {
      std::ostringstream what;
      what << "row " << i << ": P(P(v)) = " << zz[i] << ", P(v) = " << z[i]
           << " (not idempotent)";
      Fail(result, what.str());
      return;
    }
  }
  const double own = Distance(v, z);
  for (const Vector& w : members) {
    ++result->checked;
    const double other = Distance(v, w);
    if (own > other + options.tolerance * std::max(1.0, other)) {
      std::ostringstream what;
      what << "|v - P(v)| = " << own << " exceeds |v - w| = " << other
           << " for a point w of the set (not nearest)";
      Fail(result, what.str());
      return;
    }
  }
}

}  // namespace

std::ostream& operator<<(std::ostream& out, const CheckResult& result) {
  out << (result.passed ? "passed" : "failed: " + result.failure) << " ("
      << result.checked << " checked, " << result.skipped
      << " skipped near kinks)";
  return out;
}

CheckResult CheckJacobian(const StencilFunction& f, const Trajectory& q,
                          const CheckOptions& options) {
  CheckShape(f, q);
  CheckResult result;
  std::mt19937 rng(options.seed);
  for (int t = 0; t < f.num_terms(); ++t) {
    const Vector x = StencilOf(f, t, q);
    CheckTermAt(f, t, x, options, &result);
    for (int s = 0; s < options.samples; ++s) {
      CheckTermAt(f, t, Perturbed(x, options.spread, &rng), options, &result);
    }
  }
  return result;
}

CheckResult CheckProjection(const Constraint& c, const Trajectory& q,
                            const CheckOptions& options) {
  CheckShape(c, q);
  CheckResult result;
  std::mt19937 rng(options.seed);
  const Vector d = StackedValues(c, q);
  std::vector<Vector> members;
  for (int s = 0; s < options.samples; ++s) {
    members.push_back(Projected(c, Perturbed(d, options.spread, &rng)));
  }
  CheckProjectionAt(c, d, members, options, &result);
  for (int s = 0; s < options.samples; ++s) {
    CheckProjectionAt(c, Perturbed(d, options.spread, &rng), members, options,
                      &result);
  }
  return result;
}

}  // namespace vigil::testing

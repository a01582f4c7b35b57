#include "solver/residuals.h"

#include <algorithm>
#include <cmath>

#include "common/vector_norms.h"

namespace vigil::internal {
// Adds one_ into *sum over constraint c's columns, zeroes them again and
// returns |one_|^2.  Touching only c's columns keeps Compute linear in the
// problem's size (it zeroed and summed all n entries per constraint: at
// 1000 agents x 1000 steps, 3 700 constraints x 2 M variables per
// iteration).  The sums get the same additions in the same constraint
// order as before, so they are the same bits.
double ResidualMeter::Drain(const AdmmConstraints& admm, int c,
                            std::vector<double>* sum) {
  double squared = 0.0;
  admm.ForEachColumn(c, [&](int column) {
    const double v = one_[column];
    if (v == 0.0) return;  // untouched, or a repeat already drained
    squared += v * v;
    (*sum)[column] += v;
    one_[column] = 0.0;
  });
  return squared;
}

void ResidualMeter::Compute(
    const AdmmConstraints& admm, const StackedValues& values,
    std::span<const double> w, int n, std::span<const double> z,
    std::span<const double> z_prev, std::span<const double> u,
    std::span<const double> rho, const SolverOptions& options) {
  const int num_constraints = admm.num_constraints();
  const int m = static_cast<int>(z.size());
  const double sqrt_n = std::sqrt(static_cast<double>(n));
  constraints_.resize(num_constraints);
  dz_.resize(m);
  for (int r = 0; r < m; ++r) dz_[r] = z[r] - z_prev[r];
  dual_sum_.assign(n, 0.0);
  scale_sum_.assign(n, 0.0);
  one_.assign(n, 0.0);  // kept zero between constraints by Drain
  double primal_sq = 0.0, d_sq = 0.0, z_sq = 0.0;
  for (int c = 0; c < num_constraints; ++c) {
    ConstraintResidual& out = constraints_[c];
    double rc = 0.0, dc = 0.0, zc = 0.0;
    const int begin = admm.row_begin(c);
    const int end = admm.row_end(c);
    for (int r = begin; r < end; ++r) {
      const double e = w[r] - z[r];
      rc += e * e;
      dc += w[r] * w[r];
      zc += z[r] * z[r];
    }
    primal_sq += rc;
    d_sq += dc;
    z_sq += zc;
    out.primal = std::sqrt(rc);
    out.primal_tolerance =
        options.primal_tolerance_abs *
            std::sqrt(static_cast<double>(end - begin)) +
        options.primal_tolerance_rel * std::sqrt(std::max(dc, zc));
    admm.TransposeMultiplyAdd(values, c, rho[c], dz_.data(), one_.data());
    out.dual = std::sqrt(Drain(admm, c, &dual_sum_));
    admm.TransposeMultiplyAdd(values, c, rho[c], u.data(), one_.data());
    out.dual_tolerance =
        options.dual_tolerance_abs * sqrt_n +
        options.dual_tolerance_rel * std::sqrt(Drain(admm, c, &scale_sum_));
  }
  primal_ = std::sqrt(primal_sq);
  dual_ = std::sqrt(SquaredNorm(dual_sum_));
  primal_tolerance_ =
      options.primal_tolerance_abs * std::sqrt(m) +
      options.primal_tolerance_rel * std::sqrt(std::max(d_sq, z_sq));
  dual_tolerance_ =
      options.dual_tolerance_abs * sqrt_n +
      options.dual_tolerance_rel * std::sqrt(SquaredNorm(scale_sum_));
}

bool ResidualMeter::Converged(double scale) const {
  return dual_ <= scale * dual_tolerance_ && PrimalConverged(scale);
}

bool ResidualMeter::PrimalConverged(double scale) const {
  for (const ConstraintResidual& c : constraints_) {
    if (c.primal > scale * c.primal_tolerance) return false;
  }
  return true;
}

}  // namespace vigil::internal

#include "solver/safeguarded_penalty.h"

#include <algorithm>
#include <cmath>

namespace vigil::internal {

bool GrowPenalties(const PenaltyGrowthRule& rule,
                   std::span<const ConstraintResidual> residuals,
                   std::span<const double> violation,
                   std::span<const int> offsets, std::vector<double>* previous,
                   std::vector<double>* rho, std::vector<double>* u) {
  const size_t n = rho->size();
  const bool first = previous->size() != n;
  bool changed = false;
  for (size_t c = 0; c < n; ++c) {
    const double v = residuals[c].primal;
    const bool violated =
        c < violation.size() && violation[c] > rule.feasibility_tolerance;
    const bool stalled = v > residuals[c].primal_tolerance && !first &&
                         v > rule.decrease * (*previous)[c];
    const bool verifier_gap = v <= residuals[c].primal_tolerance && violated;
    if (!stalled && !verifier_gap) continue;
    const double old_rho = (*rho)[c];
    const double new_rho = std::min(old_rho * rule.growth, rule.max_rho);
    if (new_rho <= old_rho) continue;
    (*rho)[c] = new_rho;
    const double scale = old_rho / new_rho;
    for (int r = offsets[c]; r < offsets[c + 1]; ++r) (*u)[r] *= scale;
    changed = true;
  }
  previous->resize(n);
  for (size_t c = 0; c < n; ++c) (*previous)[c] = residuals[c].primal;
  return changed;
}

int SafeguardMultipliers(std::span<const int> offsets,
                         std::span<const double> rho, double bound,
                         std::span<double> u) {
  int clipped = 0;
  for (size_t c = 0; c < rho.size(); ++c) {
    const double limit = bound / rho[c];
    for (int r = offsets[c]; r < offsets[c + 1]; ++r) {
      const double v = std::clamp(u[r], -limit, limit);
      clipped += v != u[r] ? 1 : 0;
      u[r] = v;
    }
  }
  return clipped;
}

double InnerTolerance(int k, double initial, double shrink,
                      double final_tolerance) {
  return std::max(final_tolerance,
                  initial * std::pow(shrink, static_cast<double>(k - 1)));
}

}  // namespace vigil::internal

#include "solver/infeasibility_detector.h"

#include <cmath>
#include <utility>

namespace vigil::internal {

void InfeasibilityDetector::Reset(const AdmmConstraints& admm,
                                  std::span<const double> u,
                                  std::span<const double> rho, double primal) {
  const int num_constraints = admm.num_constraints();
  y_start_.resize(u.size());
  for (int c = 0; c < num_constraints; ++c) {
    for (int r = admm.row_begin(c); r < admm.row_end(c); ++r) {
      y_start_[r] = rho[c] * u[r];
    }
  }
  rho_sum_.assign(num_constraints, 0.0);
  growth_.resize(num_constraints, 0.0);
  count_ = 0;
  primal_at_start_ = primal;
}

bool InfeasibilityDetector::Record(const AdmmConstraints& admm,
                                   std::span<const double> u,
                                   std::span<const double> rho, double primal,
                                   double primal_tolerance) {
  const int num_constraints = static_cast<int>(rho_sum_.size());
  for (int c = 0; c < num_constraints; ++c) rho_sum_[c] += rho[c];
  if (++count_ < window_) return false;
  // A constraint is at fault when its figure exceeds the threshold and did
  // not decay (kept at least half of its value) since the previous window.
  std::vector<int> flagged;
  for (int c = 0; c < num_constraints; ++c) {
    double sq = 0.0;
    for (int r = admm.row_begin(c); r < admm.row_end(c); ++r) {
      const double dy = rho[c] * u[r] - y_start_[r];
      sq += dy * dy;
    }
    const double previous = growth_[c];
    growth_[c] = std::sqrt(sq) / rho_sum_[c];
    if (growth_[c] > threshold_ && growth_[c] >= 0.5 * previous) {
      flagged.push_back(c);
    }
  }
  const bool stalled =
      primal > primal_tolerance && primal > 0.5 * primal_at_start_;
  // The first window holds the transient from the initial guess; a verdict
  // needs two consecutive suspicious windows.
  const bool suspicious = stalled && !flagged.empty() && windows_closed_ > 0;
  const bool infeasible = suspicious && previous_suspicious_;
  previous_suspicious_ = suspicious;
  ++windows_closed_;
  at_fault_ = std::move(flagged);
  Reset(admm, u, rho, primal);
  return infeasible;
}

}  // namespace vigil::internal

#include "solver/infeasibility_detector.h"

#include <algorithm>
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
  rho_start_.assign(rho.begin(), rho.end());
  growth_.resize(num_constraints, 0.0);
  count_ = 0;
  primal_at_start_ = primal;
}

// Adds the constraints that hold the conflict in place without being
// violated themselves: their multiplier |rho_c u_c| is at least a tenth of
// the largest multiplier among those already at fault.
void InfeasibilityDetector::AddBinding(const AdmmConstraints& admm,
                                       std::span<const double> u,
                                       std::span<const double> rho) {
  std::vector<double> multiplier(admm.num_constraints(), 0.0);
  for (int c = 0; c < admm.num_constraints(); ++c) {
    double sq = 0.0;
    for (int r = admm.row_begin(c); r < admm.row_end(c); ++r) sq += u[r] * u[r];
    multiplier[c] = rho[c] * std::sqrt(sq);
  }
  double largest = 0.0;
  for (const int c : at_fault_) largest = std::max(largest, multiplier[c]);
  for (int c = 0; c < admm.num_constraints(); ++c) {
    if (multiplier[c] > 0.0 && multiplier[c] >= 0.1 * largest &&
        std::find(at_fault_.begin(), at_fault_.end(), c) == at_fault_.end()) {
      at_fault_.push_back(c);
    }
  }
  std::sort(at_fault_.begin(), at_fault_.end());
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
    // The penalty rule raises rho while the primal residual dominates: an
    // infeasible constraint's rho climbs (or sits at its cap).
    const bool rho_climbs =
        !adaptive_rho_ || rho[c] >= 10.0 * rho_start_[c] || rho[c] >= max_rho_;
    if (growth_[c] > threshold_ && growth_[c] >= 0.5 * previous && rho_climbs) {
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
  if (infeasible) AddBinding(admm, u, rho);
  Reset(admm, u, rho, primal);
  return infeasible;
}

}  // namespace vigil::internal

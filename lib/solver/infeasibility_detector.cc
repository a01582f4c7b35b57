#include "solver/infeasibility_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "common/vector_norms.h"

namespace vigil::internal {
namespace {

// Random signs for the reference pull: this many sign patterns.
constexpr int kSignPatterns = 4;

// A fixed pseudo-random sign per (row, pattern): deterministic runs.
double Sign(int row, int pattern) {
  std::uint64_t x = (static_cast<std::uint64_t>(row) << 8) ^
                    static_cast<std::uint64_t>(pattern) ^ 0x9e3779b97f4a7c15ULL;
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return (x & 1) != 0 ? 1.0 : -1.0;
}

}  // namespace

void InfeasibilityDetector::Reset(const AdmmConstraints& admm,
                                  std::span<const double> u,
                                  std::span<const double> rho) {
  const int num_constraints = admm.num_constraints();
  y_start_.resize(u.size());
  for (int c = 0; c < num_constraints; ++c) {
    for (int r = admm.row_begin(c); r < admm.row_end(c); ++r) {
      y_start_[r] = rho[c] * u[r];
    }
  }
  rho_sum_.assign(num_constraints, 0.0);
  rho_half_sum_.assign(num_constraints, 0.0);
  rho_start_.assign(rho.begin(), rho.end());
  growth_.resize(num_constraints, 0.0);
  dual_growth_.resize(num_constraints, 0.0);
  count_ = 0;
}

std::vector<int> InfeasibilityDetector::CloseWindow(
    const AdmmConstraints& admm, std::span<const double> u,
    std::span<const double> rho) {
  const int num_constraints = static_cast<int>(rho_sum_.size());
  std::vector<int> persistent;
  at_max_.assign(num_constraints, 0);
  unchanged_.assign(num_constraints, 0);
  for (int c = 0; c < num_constraints; ++c) {
    double sq = 0.0;
    for (int r = admm.row_begin(c); r < admm.row_end(c); ++r) {
      const double dy = rho[c] * u[r] - y_start_[r];
      sq += dy * dy;
    }
    const double previous = growth_[c];
    dual_growth_[c] = std::sqrt(sq);
    growth_[c] = dual_growth_[c] / rho_sum_[c];
    at_max_[c] = rho_start_[c] >= max_rho_ && rho[c] >= max_rho_;
    // The penalty rule raises rho while the residual does not halve: an
    // infeasible constraint's rho climbs (or sits at its cap).
    const bool rho_climbs =
        !adaptive_rho_ || rho[c] >= 10.0 * rho_start_[c] || rho[c] >= max_rho_;
    // Neither decaying (converging) nor jumping (a transient after the
    // iterate switched basins) since the previous window.
    const bool steady =
        growth_[c] >= 0.5 * previous && growth_[c] <= 2.0 * previous;
    unchanged_[c] = std::abs(growth_[c] - previous) <= kUnchanged * previous;
    if (windows_closed_ > 0 && growth_[c] > threshold_ && steady &&
        rho_climbs) {
      persistent.push_back(c);
    }
  }
  ++windows_closed_;
  return persistent;
}

// At half the window: the duals then, to compare the window's halves.
void InfeasibilityDetector::Accumulate(const AdmmConstraints& admm,
                                       std::span<const double> u,
                                       std::span<const double> rho) {
  for (size_t c = 0; c < rho_sum_.size(); ++c) rho_sum_[c] += rho[c];
  if (++count_ != window_ / 2) return;
  rho_half_sum_ = rho_sum_;
  y_half_.resize(u.size());
  for (int c = 0; c < admm.num_constraints(); ++c) {
    for (int r = admm.row_begin(c); r < admm.row_end(c); ++r) {
      y_half_[r] = rho[c] * u[r];
    }
  }
}

// Every persistent constraint's mean residual the same (within kUnchanged)
// in both halves of the window: the iterate settled inside the window.
bool InfeasibilityDetector::SettledInWindow(
    const AdmmConstraints& admm, std::span<const double> u,
    std::span<const double> rho, const std::vector<int>& persistent) const {
  if (persistent.empty() || y_half_.size() != u.size()) return false;
  for (const int c : persistent) {
    double first_sq = 0.0, second_sq = 0.0;
    for (int r = admm.row_begin(c); r < admm.row_end(c); ++r) {
      const double a = y_half_[r] - y_start_[r];
      const double b = rho[c] * u[r] - y_half_[r];
      first_sq += a * a;
      second_sq += b * b;
    }
    const double first = std::sqrt(first_sq) / rho_half_sum_[c];
    const double second =
        std::sqrt(second_sq) / (rho_sum_[c] - rho_half_sum_[c]);
    if (!(std::abs(first - second) <= kUnchanged * second)) return false;
  }
  return true;
}

// kappa = |J~^T dy| / RMS_s |J~^T (s o dy)|, dy the window's dual growth.
double InfeasibilityDetector::Stationarity(const AdmmConstraints& admm,
                                           const StackedValues& values,
                                           int num_variables,
                                           std::span<const double> u,
                                           std::span<const double> rho) {
  const int rows = admm.num_rows();
  scratch_.row_growth.resize(rows);
  for (int c = 0; c < admm.num_constraints(); ++c) {
    for (int r = admm.row_begin(c); r < admm.row_end(c); ++r) {
      scratch_.row_growth[r] = rho[c] * u[r] - y_start_[r];
    }
  }
  if (!(Norm(scratch_.row_growth) > 0.0)) return 1.0;  // no growth
  auto pull = [&](const std::vector<double>& weighted) {
    scratch_.pull.assign(num_variables, 0.0);
    for (int c = 0; c < admm.num_constraints(); ++c) {
      admm.TransposeMultiplyAdd(values, c, 1.0, weighted.data(),
                                scratch_.pull.data());
    }
    return Norm(scratch_.pull);
  };
  const double net = pull(scratch_.row_growth);
  // The Jacobian's RMS row norm |J~|_F / sqrt(m), estimated with random
  // signs (E |J~^T s|^2 = |J~|_F^2): the pull one unit of dual growth
  // exerts on a typical row.
  double frobenius_sq = 0.0;
  scratch_.signs.resize(rows);
  for (int s = 0; s < kSignPatterns; ++s) {
    for (int r = 0; r < rows; ++r) scratch_.signs[r] = Sign(r, s);
    const double p = pull(scratch_.signs);
    frobenius_sq += p * p / kSignPatterns;
  }
  const double typical = std::sqrt(frobenius_sq / rows);
  if (!(typical > 0.0)) return 0.0;  // nothing can move any row
  return net / (Norm(scratch_.row_growth) * typical);
}

std::vector<int> InfeasibilityDetector::Conflict(
    const std::vector<int>& persistent) const {
  double largest = 0.0;
  for (const int c : persistent) largest = std::max(largest, dual_growth_[c]);
  std::vector<int> out;
  for (int c = 0; c < static_cast<int>(dual_growth_.size()); ++c) {
    if (dual_growth_[c] > 0.0 &&
        dual_growth_[c] >= kSignificantGrowth * largest) {
      out.push_back(c);
    }
  }
  return out;
}

bool InfeasibilityDetector::Verdict(bool suspicious, bool settled,
                                    const AdmmConstraints& admm,
                                    std::span<const double> u,
                                    std::span<const double> rho,
                                    std::vector<int> persistent) {
  // A verdict needs two consecutive suspicious windows, or one in which
  // the iterate had already settled.
  const bool infeasible = suspicious && (previous_suspicious_ || settled);
  previous_suspicious_ = suspicious;
  at_fault_ = infeasible ? Conflict(persistent) : std::move(persistent);
  Reset(admm, u, rho);
  return infeasible;
}

// Every persistent constraint's residual unchanged since the previous
// window and its rho at the cap (or not adapted): the iterate is a fixed
// point of ADMM whose duals grow linearly.
bool InfeasibilityDetector::AtFixedPoint(
    const std::vector<int>& persistent) const {
  if (persistent.empty()) return false;
  for (const int c : persistent) {
    if (unchanged_[c] == 0 || (adaptive_rho_ && at_max_[c] == 0)) return false;
  }
  return true;
}

bool InfeasibilityDetector::Record(const AdmmConstraints& admm,
                                   const StackedValues& values,
                                   int num_variables, std::span<const double> u,
                                   std::span<const double> rho) {
  Accumulate(admm, u, rho);
  if (count_ < window_) return false;
  std::vector<int> persistent = CloseWindow(admm, u, rho);
  kappa_ = 1.0;
  if (!persistent.empty()) {
    kappa_ = Stationarity(admm, values, num_variables, u, rho);
  }
  // The pulls cancel; or they mostly cancel (an inexact q-step at a huge
  // rho leaves some) and nothing moves any more.
  const bool suspicious =
      !persistent.empty() &&
      (kappa_ <= kStationarity ||
       (kappa_ <= kPartialStationarity && AtFixedPoint(persistent)));
  const bool settled =
      kappa_ <= kStationarity && SettledInWindow(admm, u, rho, persistent);
  return Verdict(suspicious, settled, admm, u, rho, std::move(persistent));
}

bool InfeasibilityDetector::Record(const AdmmConstraints& admm,
                                   std::span<const double> u,
                                   std::span<const double> rho,
                                   double /*primal*/,
                                   double /*primal_tolerance*/) {
  Accumulate(admm, u, rho);
  if (count_ < window_) return false;
  std::vector<int> persistent = CloseWindow(admm, u, rho);
  // Without the certificate: ADMM must sit at a fixed point with the
  // penalty rule at its cap (a slowly moving feasible iterate does not).
  const bool suspicious = AtFixedPoint(persistent);
  return Verdict(suspicious, false, admm, u, rho, std::move(persistent));
}

template <class Self, class Visitor>
void InfeasibilityDetector::VisitFields(Self& self, Visitor& v) {
  v.Field("max_rho", self.max_rho_);
  v.Field("count", self.count_);
  v.Field("windows_closed", self.windows_closed_);
  v.Field("previous_suspicious", self.previous_suspicious_);
  v.Field("kappa", self.kappa_);
  v.Field("y_start", self.y_start_);
  v.Field("y_half", self.y_half_);
  v.Field("rho_sum", self.rho_sum_);
  v.Field("rho_half_sum", self.rho_half_sum_);
  v.Field("rho_start", self.rho_start_);
  v.Field("growth", self.growth_);
  v.Field("dual_growth", self.dual_growth_);
  v.Field("at_max", self.at_max_);
  v.Field("unchanged", self.unchanged_);
  v.Field("at_fault", self.at_fault_);
}

void InfeasibilityDetector::Save(CarryWriter out) const {
  VisitFields(*this, out);
}

bool InfeasibilityDetector::Restore(CarryReader in) {
  InfeasibilityDetector d = *this;
  VisitFields(d, in);
  if (!in.ok()) return false;
  *this = std::move(d);
  return true;
}

}  // namespace vigil::internal

#include "solver/penalty.h"

#include <algorithm>

namespace vigil::internal {

PenaltyRule::Options PenaltyRule::FromSolverOptions(
    const SolverOptions& options) {
  Options rule;
  rule.adaptive = options.adaptive_rho;
  rule.growth = options.rho_tau;
  rule.balance_ratio = options.rho_mu;
  rule.residual_balancing = options.residual_balancing;
  rule.per_constraint = options.per_constraint_rho;
  rule.min_rho = options.min_rho;
  rule.max_rho = options.max_rho;
  rule.feasibility_tolerance = options.feasibility_tolerance;
  return rule;
}

PenaltyRule::PenaltyRule(const Options& options) : options_(options) {}

// The method of multipliers' rule on r (previous check: `previous`).
double PenaltyRule::HalvingFactor(const ConstraintResidual& r, double previous,
                                  bool feasible) const {
  if (r.primal <= r.primal_tolerance) {
    return feasible ? 1.0 / options_.growth : options_.growth;
  }
  return r.primal > options_.halving_ratio * previous ? options_.growth : 1.0;
}

// Residual balancing on residuals relative to their tolerances (unit-free:
// r is in metres, s in the objective's units per metre).
double PenaltyRule::BalanceFactor(const ConstraintResidual& r,
                                  bool feasible) const {
  constexpr double kTiny = 1e-300;
  if (r.primal <= r.primal_tolerance && !feasible) {
    return options_.growth;  // a failed polish
  }
  const double rn = r.primal / std::max(r.primal_tolerance, kTiny);
  const double sn = r.dual / std::max(r.dual_tolerance, kTiny);
  if (rn > options_.balance_ratio * sn) return options_.growth;
  if (sn > options_.balance_ratio * rn) return 1.0 / options_.growth;
  return 1.0;
}

double PenaltyRule::Factor(const ConstraintResidual& r, double previous,
                           bool feasible) const {
  return options_.residual_balancing ? BalanceFactor(r, feasible)
                                     : HalvingFactor(r, previous, feasible);
}

double PenaltyRule::NewRho(double old_rho, double factor, double rho_0) const {
  const double floor =
      factor < 1.0 ? std::max(options_.min_rho, rho_0) : options_.min_rho;
  return std::clamp(std::max(old_rho * factor, floor), options_.min_rho,
                    options_.max_rho);
}

PenaltyRule::Measurement PenaltyRule::Measurement::Of(
    const ResidualMeter& meter, std::span<const double> violation) {
  Measurement measured;
  measured.total.primal = meter.primal();
  measured.total.dual = meter.dual();
  measured.total.primal_tolerance = meter.primal_tolerance();
  measured.total.dual_tolerance = meter.dual_tolerance();
  measured.constraints = meter.constraints();
  measured.violation = violation;
  return measured;
}

bool PenaltyRule::Update(int iteration, const Measurement& measured,
                         const AdmmConstraints& rows, double rho_0,
                         std::vector<double>* rho, std::vector<double>* u) {
  const size_t n = rho->size();
  previous_primal_.resize(n, 0.0);
  if (!options_.adaptive || iteration % options_.check_interval != 0) {
    return false;
  }
  const std::span<const double> violation = measured.violation;
  const auto feasible = [&](size_t c) {
    return c >= violation.size() ||
           violation[c] <= options_.feasibility_tolerance;
  };
  bool all_feasible = true;
  for (size_t c = 0; c < n; ++c) all_feasible &= feasible(c);
  const double shared =
      Factor(measured.total, previous_total_primal_, all_feasible);
  previous_total_primal_ = measured.total.primal;
  bool changed = false;
  for (size_t c = 0; c < n; ++c) {
    const ConstraintResidual& rc = measured.constraints[c];
    const double factor = options_.per_constraint
                              ? Factor(rc, previous_primal_[c], feasible(c))
                              : shared;
    previous_primal_[c] = rc.primal;
    const double old_rho = (*rho)[c];
    const double new_rho = NewRho(old_rho, factor, rho_0);
    if (new_rho == old_rho) continue;
    changed = true;
    (*rho)[c] = new_rho;
    const double scale = old_rho / new_rho;
    const int index = static_cast<int>(c);
    for (int r = rows.row_begin(index); r < rows.row_end(index); ++r) {
      (*u)[r] *= scale;
    }
  }
  return changed;
}

}  // namespace vigil::internal

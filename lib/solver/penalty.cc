#include "solver/penalty.h"

#include <algorithm>

namespace vigil::internal {
namespace {

// Penalties are judged every this many iterations: an inexact q-step or
// two must pass before a residual can be expected to halve.  Measured:
// every iteration, paper test 2 ends at max_iterations; every 5, the
// 30 x 200 scaling test does; every 2, both converge.
constexpr int kCheckInterval = 2;

// The factor for a residual r (previous check: r_prev) and tolerance;
// `feasible`: the verifier sees the constraint within feasibility_tolerance.
double Factor(const SolverOptions& options, double r, double r_prev,
              double tolerance, bool feasible) {
  if (r <= tolerance) return feasible ? 1.0 / options.rho_tau : options.rho_tau;
  return r > 0.5 * r_prev ? options.rho_tau : 1.0;
}

// Residual balancing on residuals relative to their tolerances (unit-free:
// r is in metres, s in the objective's units per metre).
double BalanceFactor(const SolverOptions& options, double r, double r_tol,
                     double s, double s_tol, bool feasible) {
  constexpr double kTiny = 1e-300;
  if (r <= r_tol && !feasible) return options.rho_tau;  // failed polish
  const double rn = r / std::max(r_tol, kTiny);
  const double sn = s / std::max(s_tol, kTiny);
  if (rn > options.rho_mu * sn) return options.rho_tau;
  if (sn > options.rho_mu * rn) return 1.0 / options.rho_tau;
  return 1.0;
}

// The factor for one constraint's residuals (or the totals').
double RuleFactor(const SolverOptions& options, const ConstraintResidual& rc,
                  double r_prev, bool feasible) {
  if (options.residual_balancing) {
    return BalanceFactor(options, rc.primal, rc.primal_tolerance, rc.dual,
                         rc.dual_tolerance, feasible);
  }
  return Factor(options, rc.primal, r_prev, rc.primal_tolerance, feasible);
}

}  // namespace

bool AdaptPenalty(const SolverOptions& options, const ResidualMeter& residuals,
                  const AdmmConstraints& admm, double rho_floor,
                  std::span<const double> violation, std::vector<double>* rho,
                  std::vector<double>* u, std::vector<double>* previous_primal,
                  int iteration) {
  const size_t n = rho->size();
  const auto feasible = [&](size_t c) {
    return c >= violation.size() ||
           violation[c] <= options.feasibility_tolerance;
  };
  bool all_feasible = true;
  for (size_t c = 0; c < n; ++c) all_feasible &= feasible(c);
  // Slot n holds the total's previous value.
  previous_primal->resize(n + 1, 0.0);
  if (!options.adaptive_rho || iteration % kCheckInterval != 0) return false;
  ConstraintResidual total;
  total.primal = residuals.primal();
  total.dual = residuals.dual();
  total.primal_tolerance = residuals.primal_tolerance();
  total.dual_tolerance = residuals.dual_tolerance();
  const double shared =
      RuleFactor(options, total, (*previous_primal)[n], all_feasible);
  (*previous_primal)[n] = residuals.primal();
  bool changed = false;
  for (size_t c = 0; c < n; ++c) {
    const ConstraintResidual& rc = residuals.constraints()[c];
    const double factor =
        options.per_constraint_rho
            ? RuleFactor(options, rc, (*previous_primal)[c], feasible(c))
            : shared;
    (*previous_primal)[c] = rc.primal;
    const double old_rho = (*rho)[c];
    // A decrease stops at the starting rho: below it, a constraint that is
    // satisfied now and then loses its stiffness and is broken again.
    const double floor =
        factor < 1.0 ? std::max(options.min_rho, rho_floor) : options.min_rho;
    const double new_rho = std::clamp(std::max(old_rho * factor, floor),
                                      options.min_rho, options.max_rho);
    if (new_rho == old_rho) continue;
    changed = true;
    (*rho)[c] = new_rho;
    const double scale = old_rho / new_rho;
    const int c_index = static_cast<int>(c);
    for (int r = admm.row_begin(c_index); r < admm.row_end(c_index); ++r) {
      (*u)[r] *= scale;
    }
  }
  return changed;
}

}  // namespace vigil::internal

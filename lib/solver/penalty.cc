#include "solver/penalty.h"

#include <algorithm>

namespace vigil::internal {
namespace {

// Scalar rows are judged every this many iterations.
constexpr int kScalarInterval = 5;

// The factor by which rho should change for residuals (r, s).
double Factor(const SolverOptions& options, double r, double s,
              double r_tolerance, double s_tolerance) {
  if (r <= r_tolerance && s <= s_tolerance) return 1.0;
  if (r > options.rho_mu * s) return options.rho_tau;
  if (s > options.rho_mu * r) return 1.0 / options.rho_tau;
  return 1.0;
}

}  // namespace

bool AdaptPenalty(const SolverOptions& options, const ResidualMeter& residuals,
                  const AdmmConstraints& admm, std::vector<double>* rho,
                  std::vector<double>* u, std::vector<double>* previous_primal,
                  int iteration) {
  previous_primal->resize(rho->size(), 0.0);
  if (!options.adaptive_rho) return false;
  const double shared =
      Factor(options, residuals.primal(), residuals.dual(),
             residuals.primal_tolerance(), residuals.dual_tolerance());
  bool changed = false;
  for (size_t c = 0; c < rho->size(); ++c) {
    const ConstraintResidual& rc = residuals.constraints()[c];
    const int c_index = static_cast<int>(c);
    double factor = options.per_constraint_rho
                        ? Factor(options, rc.primal, rc.dual,
                                 rc.primal_tolerance, rc.dual_tolerance)
                        : shared;
    if (admm.scalar(c_index)) {
      if (iteration % kScalarInterval != 0) continue;
      const bool violated = rc.primal > rc.primal_tolerance;
      const bool stalled = violated && rc.primal > 0.5 * (*previous_primal)[c];
      // Raised while violated and not halving (method of multipliers);
      // lowered when satisfied at the check, so that a row violated only
      // now and then does not ratchet rho up without bound (paper test 3:
      // 3.6e4 after 500 iterations, and the iterate diverged).
      factor = stalled    ? options.rho_tau
               : violated ? 1.0
                          : 1.0 / options.rho_tau;
      (*previous_primal)[c] = rc.primal;
    }
    const double old_rho = (*rho)[c];
    const double new_rho =
        std::clamp(old_rho * factor, options.min_rho, options.max_rho);
    if (new_rho == old_rho) continue;
    changed = true;
    (*rho)[c] = new_rho;
    const double scale = old_rho / new_rho;
    for (int r = admm.row_begin(c_index); r < admm.row_end(c_index); ++r) {
      (*u)[r] *= scale;
    }
  }
  return changed;
}

}  // namespace vigil::internal

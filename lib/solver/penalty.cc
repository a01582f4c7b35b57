#include "solver/penalty.h"

#include <algorithm>

namespace vigil::internal {
namespace {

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
                  std::vector<double>* u) {
  if (!options.adaptive_rho) return false;
  const double shared =
      Factor(options, residuals.primal(), residuals.dual(),
             residuals.primal_tolerance(), residuals.dual_tolerance());
  bool changed = false;
  for (size_t c = 0; c < rho->size(); ++c) {
    const ConstraintResidual& rc = residuals.constraints()[c];
    const double factor = options.per_constraint_rho
                              ? Factor(options, rc.primal, rc.dual,
                                       rc.primal_tolerance, rc.dual_tolerance)
                              : shared;
    const double old_rho = (*rho)[c];
    const double new_rho =
        std::clamp(old_rho * factor, options.min_rho, options.max_rho);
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

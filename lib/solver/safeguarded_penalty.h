// The rules of the safeguarded augmented Lagrangian (ALGENCAN: Andreani,
// Birgin, Martinez and Schuverdt; Birgin and Martinez, "Practical
// Augmented Lagrangian Methods for Constrained Optimization", 2014), per
// constraint c with rows [offsets[c], offsets[c+1]) of the scaled duals u
// (unscaled multipliers y = rho_c u).
#ifndef VIGIL_SOLVER_SAFEGUARDED_PENALTY_H_
#define VIGIL_SOLVER_SAFEGUARDED_PENALTY_H_

#include <span>
#include <vector>

#include "solver/residuals.h"

namespace vigil::internal {

struct PenaltyGrowthRule {
  double growth = 10.0;   // gamma
  double decrease = 0.5;  // tau
  double max_rho = 1e8;
  double feasibility_tolerance = 1e-6;
};

// The penalty only grows: rho_c *= gamma (at most max_rho) when
//   V_c > tol_c and V_c > tau V_c(previous outer iteration),
// V_c = |w_c - z_c| the constraint's infeasibility (ALGENCAN's
// max(g, -mu_bar / rho) for inequalities), tol_c its primal tolerance;
// and when V_c <= tol_c while the verifier sees c violated by more than
// the feasibility tolerance (`violation`, empty: none violated), since the
// ADMM-row tolerance is far looser than the verifier's.  u_c is rescaled by
// rho_old / rho_new, so that y is unchanged.  `previous` holds V_c of the
// last call (empty on the first: no growth for lack of progress then).
// Returns true when some rho changed.
bool GrowPenalties(const PenaltyGrowthRule& rule,
                   std::span<const ConstraintResidual> residuals,
                   std::span<const double> violation,
                   std::span<const int> offsets, std::vector<double>* previous,
                   std::vector<double>* rho, std::vector<double>* u);

// The multiplier safeguard: y = rho_c u projected onto [-bound, bound] per
// row, i.e. u clipped to +-bound / rho_c.  Returns the rows clipped.
int SafeguardMultipliers(std::span<const int> offsets,
                         std::span<const double> rho, double bound,
                         std::span<double> u);

// The inner tolerance of outer iteration k >= 1:
//   max(final_tolerance, initial * shrink^(k-1)).
double InnerTolerance(int k, double initial, double shrink,
                      double final_tolerance);

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_SAFEGUARDED_PENALTY_H_

// Adaptive penalty of the augmented Lagrangian (method of multipliers):
// raise rho where the violation persists, lower it where it is gone.
#ifndef VIGIL_SOLVER_PENALTY_H_
#define VIGIL_SOLVER_PENALTY_H_

#include <span>
#include <vector>

#include "solver/admm_constraints.h"
#include "solver/residuals.h"
#include "vigil/solver.h"

namespace vigil::internal {

// Every 2 iterations (a "check"), for each constraint c with primal
// residual r_c = |w_c - z_c| and its tolerance:
//   r_c above tolerance and r_c > r_c(previous check) / 2  ->  rho *= tau;
//   r_c above tolerance and halving                        ->  unchanged;
//   r_c within tolerance, verifier sees c feasible          ->  rho /= tau,
//                                                   not below rho_floor;
//   r_c within tolerance, verifier sees c violated          ->  rho *= tau,
// clamped to [min_rho, max_rho].  `violation` holds the verifier's
// violation of each constraint (empty: treated as feasible), passed after
// a failed polish: the ADMM tolerance is far looser than
// feasibility_tolerance, and ADMM must then close the gap itself.
// `previous_primal` holds r_c of the last check (updated here).  With
// per_constraint_rho = false every constraint takes the decision made on the
// totals.  The scaled duals u are multiplied by rho_old / rho_new so that rho u
// is unchanged.  With options.residual_balancing the factor is instead
// rho_tau when r_c / eps_pri > rho_mu s_c / eps_dual, 1 / rho_tau when
// s_c / eps_dual > rho_mu r_c / eps_pri, else 1 (same floor, clamp,
// rescaling and failed-polish raise).  Returns true when some rho changed.
bool AdaptPenalty(const SolverOptions& options, const ResidualMeter& residuals,
                  const AdmmConstraints& admm, double rho_floor,
                  std::span<const double> violation, std::vector<double>* rho,
                  std::vector<double>* u, std::vector<double>* previous_primal,
                  int iteration);

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_PENALTY_H_

// Adaptive penalty (Boyd et al. 3.4.1, the paper's constants): raise rho
// when the primal residual dominates, lower it when the dual one does.
#ifndef VIGIL_SOLVER_PENALTY_H_
#define VIGIL_SOLVER_PENALTY_H_

#include <span>
#include <vector>

#include "solver/admm_constraints.h"
#include "solver/residuals.h"
#include "vigil/solver.h"

namespace vigil::internal {

// Updates rho (one entry per constraint) from the residuals:
//   |r| > mu |s|  ->  rho *= tau;   |s| > mu |r|  ->  rho /= tau,
// clamped to [min_rho, max_rho]; a constraint whose residuals both meet
// their tolerances keeps its rho.  With per_constraint_rho each constraint
// uses its own residuals, else all share the totals.  The scaled duals u
// are multiplied by rho_old / rho_new so that rho u is unchanged.
// A scalar (distance) row has z pinned at 0 while violated, so its dual
// residual is 0 and the rule above would raise its rho every iteration
// (x1.4^k); it follows the method-of-multipliers rule instead: every 5
// iterations, rho *= tau when its residual is above tolerance and did not
// halve since the last such check (`previous_primal`, updated here), and
// rho /= tau when the row is satisfied at the check, so that a row violated
// only now and then does not ratchet its rho up without bound.
// Returns true when some rho changed.
bool AdaptPenalty(const SolverOptions& options, const ResidualMeter& residuals,
                  const AdmmConstraints& admm, std::vector<double>* rho,
                  std::vector<double>* u, std::vector<double>* previous_primal,
                  int iteration);

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_PENALTY_H_

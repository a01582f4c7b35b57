// Carrying the ADMM state over when constraints are appended to a problem
// (SecureSolve's re-solves after it adds meetings or reach-set constraints).
//
// The solver's layout (lib/solver/admm_constraints.h: AdmmRows, solver.h
// SolverState): rows of constraint c are contiguous, in constraint order; a
// SeparableConstraint has num_rows() rows (D_c itself), any other
// constraint (a union: meetings, waypoints) one scalar row, its distance to
// its set.  z and u hold one value per row, rho one per constraint.
// Appending constraints therefore appends rows and penalties.
#ifndef VIGIL_SECURE_SOLVER_STATE_EXTENSION_H_
#define VIGIL_SECURE_SOLVER_STATE_EXTENSION_H_

#include "vigil/problem.h"
#include "vigil/solver.h"
#include "vigil/trajectory.h"

namespace vigil::internal {

// `state` came from a solve of `problem`'s first `old_constraints`
// constraints.  Appends fresh rows for the others, as the solver starts its
// own rows (z = P(D(q)) for separable ones, z = 0 for a scalar row, u = 0,
// rho = initial_rho: pass the solver's cold-start penalty), so the existing
// rows keep their duals.  Returns false
// and clears `state` (a cold start) when its sizes do not match the first
// old_constraints constraints.
bool ExtendSolverState(const Problem& problem, int old_constraints,
                       const Trajectory& q, double initial_rho,
                       SolverState* state);

}  // namespace vigil::internal

#endif  // VIGIL_SECURE_SOLVER_STATE_EXTENSION_H_

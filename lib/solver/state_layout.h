// The one definition of a SolverState's layout: per constraint, in problem
// order, its name, its rows of z and u (AdmmRows: the rows the solver
// iterates on, one for a union) and its terms, with the stencils of the
// terms that solves appended, so that a new copy of the problem can be
// given them back before the state is used.
#ifndef VIGIL_SOLVER_STATE_LAYOUT_H_
#define VIGIL_SOLVER_STATE_LAYOUT_H_

#include <span>
#include <string>
#include <vector>

#include "vigil/problem.h"
#include "vigil/solver_state.h"
#include "vigil/trajectory.h"

namespace vigil::internal {

// The layout of `problem` now; constraint c's terms from appended_from[c]
// on are listed as appended (none for c beyond appended_from's size).
std::vector<StateBlock> StateLayoutOf(const Problem& problem,
                                      std::span<const int> appended_from);

// Where each constraint's appended terms begin: from `layout` (a warm
// state's) for the constraints it describes, the current term count for
// the others, so that the terms listed as appended accumulate over chained
// solves.
std::vector<int> AppendedFrom(const std::vector<StateBlock>& layout,
                              const Problem& problem);

// Empty when `layout` describes `problem` (the same constraints by name,
// in order, with the same rows and terms); else why not, in one phrase.
std::string LayoutMismatch(const std::vector<StateBlock>& layout,
                           const Problem& problem);

// Gives the problem's constraints the appended terms of `layout` that they
// lack (Constraint::RestoreTerm).  Empty on success, else why not; the
// terms are checked before any is appended.
std::string RestoreTerms(const std::vector<StateBlock>& layout,
                         Problem* problem);

// Extends `state` (of the problem's first layout.size() constraints) by
// the constraints appended since: z = P(D_c(q)) for a separable one, 0 for
// a union's row (the projection of a distance onto (-inf, 0]), u = 0, rho
// = `rho`.  Only the duals and penalties carry over: `state.carry` is
// cleared (the problem changed, so nothing else continues).  False, with
// `state` cleared, when the state does not describe those constraints.
bool ExtendState(const Problem& problem, const Trajectory& q, double rho,
                 SolverState* state);

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_STATE_LAYOUT_H_

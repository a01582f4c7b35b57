// Initial repair: routes an initial guess around the forbidden zones it
// runs through, before ADMM starts (docs/algorithm.md, "Initial repair").
//
// A path through the middle of a zone has no sideways gradient: each
// position is pushed out of its own nearest face, in opposite directions
// (a "tunnel").  Rerouting each crossing along the shortest way round the
// zone picks one side per agent and crossing, which the solver then keeps.
#ifndef VIGIL_SOLVER_INITIAL_REPAIR_H_
#define VIGIL_SOLVER_INITIAL_REPAIR_H_

#include "vigil/problem.h"
#include "vigil/solver.h"
#include "vigil/trajectory.h"

namespace vigil::internal {

class StopCondition;

// For every 2-D zone constraint and agent, each maximal run of segments
// q_a..q_b that meets the zone (grown by its margin) is replaced by the
// shortest path from q_a to q_b round the zone, through its vertices grown
// by a clearance and inside the problem's keep-in bounds, with the free
// positions a+1..b-1 spread evenly along it.  The run is first widened by
// free positions on both sides (at most its own length each side) until
// the path fits in the travel bound.  Runs whose end is inside the zone
// (a fixed start or goal) or that have no path inside the bounds are left.
// A few passes handle detours that enter another zone.  3-D problems are
// left unchanged.  Returns the number of runs rerouted.
//
// `stop` (may be null) is checked before each zone and agent: once it
// stops, the repair returns with the runs rerouted so far (each rerouted
// whole, so q stays a complete plan).
int RepairInitialGuess(const Problem& problem, Trajectory* q,
                       StopCondition* stop = nullptr);

// Whether a cold solve repairs its guess: options.initial_repair, unless
// its deprecated name route_around_zones is set.
bool InitialRepairOn(const SolverOptions& options);

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_INITIAL_REPAIR_H_

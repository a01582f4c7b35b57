// A second start before an INFEASIBLE verdict (docs/algorithm.md,
// "Infeasibility detection", "Second start from the schedule").
//
// The detector certifies a local infeasibility: the iterate sits at a
// stationary point of the infeasibility whose multipliers pull against each
// other.  On a nonconvex problem that point may be a trap of the start.  A
// straight-line start ignores the schedule: an agent may tunnel through a
// zone, take the side on which its waypoint is out of reach, and the
// restoration of feasibility from there (the objective dropped) stalls at
// the same point.  So the verdict is checked from a second start built from
// the schedule itself; only a plan the verifier finds feasible overrules it.
#ifndef VIGIL_SOLVER_SCHEDULE_RESTART_H_
#define VIGIL_SOLVER_SCHEDULE_RESTART_H_

#include <chrono>
#include <vector>

#include "solver/symbolic_cache.h"
#include "vigil/problem.h"
#include "vigil/solver.h"
#include "vigil/trajectory.h"

namespace vigil::internal {

// The guess made to meet the schedule: every agent's path is piecewise
// linear through pins, its guessed position at step 0 and (fixed goal) at
// step T, held after its last pin (free end), and:
// - each waypoint, pinned to the agent (of its agents) whose guess passes
//   nearest, at the window's step nearest the constant-speed step
//   T |p - q_0| / (|p - q_0| + |p - q_T|) (free end: the first step at
//   which the travel bound reaches the waypoint's radius);
// - then each meeting, at the step of its window where the two guesses are
//   closest: both agents pinned min(d, their distance) apart about the
//   midpoint, along the line between them (an agent already pinned at that
//   step stays, its partner joins it, as far from it).
// Agents without pins keep `guess`.  Fixed positions are kept.
Trajectory ScheduleStart(const Problem& problem, const Trajectory& guess);

// Whether a finished solve should be checked from the schedule start: it
// ended kInfeasible after iterating (a presolve verdict is a proof), from a
// cold start.
bool ChecksVerdictFromSchedule(const SolverSummary& summary, bool warm);

// A cold solve's guess and the iterations before the solve that resumes
// it, so that a verdict reached after N iterations of one solve and M of a
// solve resuming its state is checked as in one solve of N + M: from
// ScheduleStart of the same guess, with the same iteration budget.  Kept
// in the state's carry; a state that an overruling second solve wrote has
// none (one solve checks its verdict once).
struct ScheduleChain {
  Trajectory guess;
  int iterations_before = 0;
};

// The chain `state` continues; false when it has none of q's shape.
bool ChainOf(const SolverState& state, const Trajectory& shape,
             ScheduleChain* chain);
void KeepChain(const Trajectory& guess, SolverState* state);

// Whether the second solve overrules the first's verdict: its plan is
// verified feasible (worst violation within the feasibility tolerance).
bool OverrulesVerdict(const SolverSummary& second,
                      const SolverOptions& options);

// Runs the second solve from ScheduleStart(problem, guess) when the
// schedule start differs from the guess (the caller checks
// ChecksVerdictFromSchedule), within what is left of the time limit
// counted from `began`, the start of the whole solve.  When it overrules
// the verdict, *trajectory, *summary and *state become its own (its message
// says so); otherwise the verdict stands and the message says it was
// confirmed.  total_seconds covers both solves.  Returns whether it
// overruled.
bool CheckVerdictFromSchedule(const SolverOptions& options,
                              std::chrono::steady_clock::time_point began,
                              Problem* problem, const Trajectory& guess,
                              const std::vector<int>& appended_from,
                              SymbolicCache* cache, Trajectory* trajectory,
                              SolverSummary* summary, SolverState* state);

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_SCHEDULE_RESTART_H_

// Secure-by-schedule planning: solve, audit, and add meetings that split
// the unobserved gaps whose reach sets meet protected zones, until the
// audit passes or a budget of meetings is spent (docs/security.md).
//
//   vigil::Scenario s = vigil::LoadScenario("patrol.yaml");
//   vigil::Trajectory q = s.problem.StraightLine();
//   vigil::SecureSolveSummary summary;
//   vigil::SecureSolve(s.solver, *s.observation, s.protected_zones, {},
//                      &s.problem, &q, &summary);
//   std::cout << summary.BriefReport(s.problem) << "\n";
#ifndef VIGIL_SECURE_SOLVE_H_
#define VIGIL_SECURE_SOLVE_H_

#include <optional>
#include <string>
#include <vector>

#include "vigil/audit.h"
#include "vigil/constraints.h"
#include "vigil/problem.h"
#include "vigil/scenario.h"
#include "vigil/solver.h"
#include "vigil/trajectory.h"

namespace vigil {

// The audit of `q` under the scenario's observation model and protected
// zones; unset when the scenario has no observation model.
std::optional<AuditReport> AuditScenario(const Scenario& scenario,
                                         const Trajectory& q);

struct SecureSolveOptions {
  // Meetings it may add in total (each one costs a solve).
  int budget = 8;
  // Meeting distance = distance_factor * ObservationModel::distance: the
  // slack keeps the solver's tolerance from undoing the observation.
  double distance_factor = 0.9;
  // Meeting window: the chosen step +- window_half_width, inside the gap.
  int window_half_width = 1;
  // Empty when valid; else "field = value: rule".
  std::string Validate() const;
};

// One meeting added to the problem, and the gap it was added to split.
struct SecureMeeting {
  std::string name;  // "secure/1", "secure/2", ... (unique in the problem)
  int agent_a = -1;  // the agent of the gap
  int agent_b = -1;  // its observer
  StepWindow window;
  double distance = 0.0;
  // The breach it answered: agent_a's gap (step_from, step_to; -1 = open)
  // and the zone its reach set met.
  int gap_from = 0, gap_to = 0;
  std::string zone;
};

struct SecureSolveSummary {
  SolverSummary solver;                 // of the last solve
  AuditReport audit;                    // of the returned trajectory
  std::vector<SecureMeeting> meetings;  // in the order added
  int solves = 0;
  // Why it stopped: "secure", "budget spent", "no meeting can split ...",
  // "solve did not converge ...".
  std::string message;

  // Converged and secure.
  bool Succeeded() const;
  // "secure after N meetings (S solves); <solver brief>" or the reason.
  std::string BriefReport(const Problem& problem) const;
  // One line per meeting added: name, agents, window, distance, the gap.
  std::string MeetingsReport(const Problem& problem) const;
};

// Solves `problem` from *q (warm start from `state` when not null and not
// empty), audits the result and, while it is insecure and the budget
// allows, adds to `problem` a meeting for the worst breach that can be
// split and solves again from the current plan (positions; the ADMM state
// starts afresh, as the new meeting changes its layout).  A meeting for agent
// a's gap (t1, t2) pairs a with the agent b that is nearest to it in the
// current plan at some step t of the middle half of the gap, among the
// steps where both can get within the meeting distance of each other given
// their travel bounds, starts and goals (obstacles and other constraints
// are left to the solver); its window is t +- window_half_width inside the
// gap.  Open gaps (before the first or after the last observation) are
// split near their open end.  Stops at once when a solve does not converge
// (summary->solver says why).  Throws ProblemError for invalid options or
// observation model.
void SecureSolve(const SolverOptions& options,
                 const ObservationModel& observation,
                 const std::vector<ProtectedZone>& zones,
                 const SecureSolveOptions& secure, Problem* problem,
                 Trajectory* q, SecureSolveSummary* summary,
                 SolverState* state = nullptr);

}  // namespace vigil

#endif  // VIGIL_SECURE_SOLVE_H_

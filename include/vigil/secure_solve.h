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

// How SecureSolve closes insecure gaps (docs/security.md).
enum class SecureMethod {
  // Add meetings with windows of 2 window_half_width + 1 steps.
  kMeetings,
  // Add a ReachSetConstraint for every gap between scheduled observations
  // (ScheduledObservations: checkpoints, one-step meetings) and solve once;
  // no meetings.  Secure by construction when that solve converges (with
  // both checkpoints), infeasible when a gap cannot be kept clear.
  kReach,
  // Add one-step meetings (scheduled observations); before each new
  // meeting, every gap between scheduled observations that the current
  // plan keeps clear (by reach_margin) gets a ReachSetConstraint, so later
  // solves cannot make it insecure again.
  kBoth,
};
const char* ToString(SecureMethod method);  // "meetings", "reach", "both"
// The method named by ToString; unset for another name.
std::optional<SecureMethod> ParseSecureMethod(const std::string& name);

struct SecureSolveOptions {
  SecureMethod method = SecureMethod::kBoth;
  // Meetings it may add in total (each one costs a solve).
  int budget = 8;
  // Meeting distance = s + distance_factor (D - s), D the observation
  // distance and s the problem's separation distance (0 without one): the
  // slack keeps the solver's tolerance from undoing the observation, and
  // the meeting stays compatible with the separation.
  double distance_factor = 0.9;
  // Meeting window: the chosen step +- window_half_width, inside the gap
  // (kMeetings; kBoth always uses one-step windows).
  int window_half_width = 1;
  // Margin of the reach-set constraints (kReach, kBoth), > 0.
  double reach_margin = 0.05;
  // Re-solves resume from the previous solve's ADMM state: its rows keep
  // their z, u and rho, the appended constraints' rows start fresh.  False:
  // every re-solve starts ADMM afresh from the current positions.
  bool carry_duals = true;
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
  SolverSummary solver;  // of the last solve
  // The audit of the returned trajectory; unset when no solve gave a usable
  // trajectory (invalid input, memory limit).
  std::optional<AuditReport> audit;
  std::vector<SecureMeeting> meetings;  // in the order added
  // Names of the ReachSetConstraints it added (kReach, kBoth), in order.
  std::vector<std::string> reach_constraints;
  int solves = 0;
  // ADMM iterations of each solve, in order (solves entries).
  std::vector<int> solve_iterations;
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
// split (and, with kBoth, reach-set constraints for the gaps the plan keeps
// clear) and solves again from the current plan, resuming the ADMM state
// when carry_duals (the new constraints' rows start fresh).  A meeting for
// agent a's gap (t1, t2) pairs a with the agent b that is nearest to it in the
// current plan at some step t of the middle half of the gap, among the
// steps where both can get within the meeting distance of each other given
// their travel bounds, starts, goals and forbidden zones (other
// constraints are left to the solver); its window is t +- window_half_width
// inside the gap.  Open gaps (before the first or after the last observation)
// are split near their open end.  Stops at once when a solve does not converge
// (summary->solver says why).  Throws ProblemError for invalid options,
// observation model (distance not finite and > 0) or protected zones (of
// another dimension), before it solves or changes anything.
void SecureSolve(const SolverOptions& options,
                 const ObservationModel& observation,
                 const std::vector<ProtectedZone>& zones,
                 const SecureSolveOptions& secure, Problem* problem,
                 Trajectory* q, SecureSolveSummary* summary,
                 SolverState* state = nullptr);

}  // namespace vigil

#endif  // VIGIL_SECURE_SOLVE_H_

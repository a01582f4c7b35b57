// SecureSolve: solve, audit, add a meeting for the worst splittable gap
// (and with kBoth reach-set constraints for the gaps kept clear), solve
// again from the current plan (see vigil/secure_solve.h).
#include "vigil/secure_solve.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <tuple>
#include <vector>

#include "constraints/builtin_kind.h"
#include "secure/meeting_choice.h"
#include "vigil/reach_set_constraint.h"

namespace vigil {
namespace {

using internal::Gap;

constexpr const char* kReachPrefix = "secure/reach";

// The insecure gaps, worst first: every breach's gap once, then the
// agents never observed (the whole mission is their gap).
std::vector<std::pair<Gap, std::string>> InsecureGaps(
    const AuditReport& audit) {
  std::vector<std::pair<Gap, std::string>> gaps;
  std::set<std::tuple<int, int, int>> seen;
  for (const AuditBreach& b : audit.breaches) {
    if (seen.insert({b.agent, b.step_from, b.step_to}).second) {
      gaps.push_back({Gap{b.agent, b.step_from, b.step_to}, b.zone});
    }
  }
  for (int a : audit.never_observed) gaps.push_back({Gap{a, -1, -1}, ""});
  return gaps;
}

std::string UniqueName(const Problem& problem, int* counter) {
  std::string name;
  do {
    name = "secure/" + std::to_string(++*counter);
  } while (problem.FindConstraint(name) != nullptr);
  return name;
}

// The plan keeps the gap's reach set off every zone grown by `margin`.
bool GapIsClear(const Problem& problem, const Trajectory& q, int agent,
                int from, int to, const std::vector<ProtectedZone>& zones,
                double margin) {
  const double budget = problem.max_step(agent) * (to - from);
  for (const ProtectedZone& zone : zones) {
    const double detour =
        ShortestDetourThrough(zone.zone.Inflated(margin),
                              q.position(agent, from), q.position(agent, to))
            .length;
    if (!(detour >= budget)) return false;
  }
  return true;
}

// The pieces (from, t) and (t, to) of a closed gap split at t that q does
// not keep clear of the zones grown by `margin` (an open end has no reach
// set to measure).  A split whose pieces are already clear needs no further
// meeting there, so it goes first; the nearest observer alone would favour
// the steps near a shared start, which leave most of the gap unobserved.
internal::SplitCost PiecesLeftInsecure(const Problem& problem,
                                       const Trajectory& q, const Gap& gap,
                                       const std::vector<ProtectedZone>& zones,
                                       double margin) {
  return [&problem, &q, &zones, gap, margin](int t) {
    int count = 0;
    for (const auto& [from, to] : {std::pair{gap.from, t}, {t, gap.to}}) {
      count += from >= 0 && to >= 0 &&
               !GapIsClear(problem, q, gap.agent, from, to, zones, margin);
    }
    return count;
  };
}

// Adds the meeting for the first gap (worst first) that one can split.
std::optional<SecureMeeting> AddMeeting(const AuditReport& audit,
                                        const std::vector<ProtectedZone>& zones,
                                        double margin, double distance,
                                        int half_width, const Trajectory& q,
                                        Problem* problem, int* counter) {
  // One visibility graph for all the gaps tried (meetings add no zones).
  const internal::MeetingReach reach(*problem);
  for (const auto& [gap, zone] : InsecureGaps(audit)) {
    const auto choice = internal::ChooseMeeting(
        reach, *problem, q, gap, distance, half_width,
        PiecesLeftInsecure(*problem, q, gap, zones, margin));
    if (!choice) continue;
    SecureMeeting m{UniqueName(*problem, counter),
                    gap.agent,
                    choice->observer,
                    choice->window,
                    distance,
                    gap.from,
                    gap.to,
                    zone};
    problem->AddMeeting(m.name, m.agent_a, m.agent_b, m.window, m.distance);
    return m;
  }
  return std::nullopt;
}

// `base`, or base#2, base#3, ... when a constraint of the problem (the
// caller's own) already holds the name.
std::string FreeName(const Problem& problem, const std::string& base) {
  std::string name = base;
  for (int k = 2; problem.FindConstraint(name) != nullptr; ++k) {
    name = std::string(base).append("#").append(std::to_string(k));
  }
  return name;
}

// True when `problem` has a reach-set constraint on agent's gap (from, to).
bool HasReachSet(const Problem& problem, int agent, int from, int to) {
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const auto* r = internal::KindIf<ReachSetSpec>(problem.constraint(c));
    if (r != nullptr && r->agent() == agent && r->step_from() == from &&
        r->step_to() == to) {
      return true;
    }
  }
  return false;
}

// Adds a reach-set constraint for every gap between scheduled observations
// that has none yet and, when `only_clear`, that q already keeps clear.
void AddReachSets(const ObservationModel& observation,
                  const std::vector<ProtectedZone>& zones, double margin,
                  double tolerance, bool only_clear, const Trajectory& q,
                  Problem* problem, std::vector<std::string>* added) {
  const auto steps = ScheduledObservations(*problem, observation, tolerance);
  for (int a = 0; a < problem->num_agents(); ++a) {
    for (size_t i = 1; i < steps[a].size(); ++i) {
      const int from = steps[a][i - 1], to = steps[a][i];
      if (HasReachSet(*problem, a, from, to) ||
          (only_clear &&
           !GapIsClear(*problem, q, a, from, to, zones, margin))) {
        continue;
      }
      std::string name = FreeName(
          *problem, std::string(kReachPrefix) + "/" + problem->agent(a).name +
                        "/" + std::to_string(from) + "-" + std::to_string(to));
      AddReachSetConstraint(problem, name, a, from, to, zones, margin);
      added->push_back(std::move(name));
    }
  }
}

// s + factor (D - s): inside (s, D] for separation s < D (the loader
// requires D > s).
double MeetingDistance(const Problem& problem,
                       const ObservationModel& observation,
                       const SecureSolveOptions& secure) {
  double separation = 0.0;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const auto* s = internal::KindIf<SeparationSpec>(problem.constraint(c));
    if (s != nullptr) separation = std::max(separation, s->distance());
  }
  separation = std::min(separation, observation.distance);
  return separation +
         secure.distance_factor * (observation.distance - separation);
}

// The penalty a cold start gives every constraint: initial_rho / L^2, L
// the mean travel bound (1 when not finite), as the solver does for the
// information objective, so appended constraints start as they would
// alone.  The solver's own start also takes the objective's curvature
// term and clamps to [min_rho, max_rho] (lib/solver/admm.cc StartingRho),
// a value the solver does not expose.
// The audit's conditions on the model, checked before the first solve (the
// audit would refuse them only after it, with q moved and, for kReach, the
// problem extended).
void CheckModel(const Problem& problem, const ObservationModel& observation,
                const std::vector<ProtectedZone>& zones) {
  if (!std::isfinite(observation.distance) || !(observation.distance > 0.0)) {
    throw ProblemError(std::string("SecureSolve: observation distance = ")
                           .append(std::to_string(observation.distance))
                           .append(": must be finite and positive"));
  }
  for (const ProtectedZone& zone : zones) {
    if (zone.zone.dimension() != problem.dimension()) {
      throw ProblemError(std::string("SecureSolve: protected zone '")
                             .append(zone.name)
                             .append("' has dimension ")
                             .append(std::to_string(zone.zone.dimension()))
                             .append(", the problem ")
                             .append(std::to_string(problem.dimension())));
    }
  }
}

}  // namespace

const char* ToString(SecureMethod method) {
  switch (method) {
    case SecureMethod::kMeetings:
      return "meetings";
    case SecureMethod::kReach:
      return "reach";
    case SecureMethod::kBoth:
      return "both";
  }
  return "?";
}

std::optional<SecureMethod> ParseSecureMethod(const std::string& name) {
  for (SecureMethod m :
       {SecureMethod::kMeetings, SecureMethod::kReach, SecureMethod::kBoth}) {
    if (name == ToString(m)) return m;
  }
  return std::nullopt;
}

std::string SecureSolveOptions::Validate() const {
  std::ostringstream out;
  if (budget < 0) {
    out << "budget = " << budget << ": must be >= 0";
  } else if (!(distance_factor > 0.0 && distance_factor <= 1.0)) {
    out << "distance_factor = " << distance_factor << ": must be in (0, 1]";
  } else if (window_half_width < 0) {
    out << "window_half_width = " << window_half_width << ": must be >= 0";
  } else if (!(reach_margin > 0.0 && reach_margin < INFINITY)) {
    out << "reach_margin = " << reach_margin << ": must be finite and > 0";
  }
  return out.str();
}

void SecureSolve(const SolverOptions& options,
                 const ObservationModel& observation,
                 const std::vector<ProtectedZone>& zones,
                 const SecureSolveOptions& secure, Problem* problem,
                 Trajectory* q, SecureSolveSummary* summary,
                 SolverState* state) {
  const std::string invalid = secure.Validate();
  if (!invalid.empty()) throw ProblemError("SecureSolveOptions: " + invalid);
  CheckModel(*problem, observation, zones);
  *summary = SecureSolveSummary{};
  const double distance = MeetingDistance(*problem, observation, secure);
  const double tolerance = options.feasibility_tolerance;
  const int half_width =
      secure.method == SecureMethod::kBoth ? 0 : secure.window_half_width;
  Solver solver;
  if (std::string error = solver.Setup(options, problem); !error.empty()) {
    summary->solver.status = SolverStatus::kInvalidInput;
    summary->solver.message = error;
    summary->message = "solve failed: " + error;
    return;
  }
  if (state != nullptr && !state->empty()) solver.WarmStart(*q, *state);
  if (secure.method == SecureMethod::kReach) {
    AddReachSets(observation, zones, secure.reach_margin, tolerance, false, *q,
                 problem, &summary->reach_constraints);
    // A warm state given for the problem as it was gets the new rows.
    solver.AppendConstraints(*q);
  }
  int counter = 0;
  for (;;) {
    solver.Solve(q, &summary->solver);
    if (state != nullptr &&
        summary->solver.status != SolverStatus::kInvalidInput) {
      *state = solver.state();
    }
    ++summary->solves;
    summary->solve_iterations.push_back(summary->solver.iterations);
    if (!summary->solver.IsSolutionUsable()) {
      summary->message = "solve failed: " + summary->solver.message;
      return;
    }
    summary->audit = AuditPlan(*problem, *q, observation, zones);
    if (summary->solver.status != SolverStatus::kConverged) {
      summary->message = std::string("solve did not converge (") +
                         ToString(summary->solver.status) + ")";
      return;
    }
    if (summary->audit->secure) {
      summary->message = "secure";
      return;
    }
    if (secure.method == SecureMethod::kReach) {
      summary->message =
          "the reach-set constraints leave gaps the audit finds insecure "
          "(open gaps without checkpoints, or never observed agents)";
      return;
    }
    if (static_cast<int>(summary->meetings.size()) >= secure.budget) {
      summary->message =
          "budget of " + std::to_string(secure.budget) + " meetings spent";
      return;
    }
    if (secure.method == SecureMethod::kBoth) {
      AddReachSets(observation, zones, secure.reach_margin, tolerance, true, *q,
                   problem, &summary->reach_constraints);
    }
    const auto added = AddMeeting(*summary->audit, zones, secure.reach_margin,
                                  distance, half_width, *q, problem, &counter);
    if (!added) {
      summary->message =
          "no meeting can split the remaining insecure gaps (too short, or "
          "no agent can get within reach)";
      return;
    }
    summary->meetings.push_back(*added);
    // The next solve starts from the current plan; the rows of the
    // constraints it already had keep their duals.
    if (solver.AppendConstraints(*q).empty() && secure.carry_duals) {
      solver.WarmStart(*q, solver.state());
    }
  }
}

}  // namespace vigil

// SecureSolve: solve, audit, add a meeting for the worst splittable gap,
// solve again from the current plan (see vigil/secure_solve.h).
#include "vigil/secure_solve.h"

#include <set>
#include <sstream>
#include <tuple>
#include <vector>

#include "secure/meeting_choice.h"

namespace vigil {
namespace {

using internal::Gap;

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

// Adds the meeting for the first gap (worst first) that one can split.
std::optional<SecureMeeting> AddMeeting(const AuditReport& audit,
                                        double distance,
                                        const SecureSolveOptions& secure,
                                        const Trajectory& q, Problem* problem,
                                        int* counter) {
  for (const auto& [gap, zone] : InsecureGaps(audit)) {
    const auto choice = internal::ChooseMeeting(*problem, q, gap, distance,
                                                secure.window_half_width);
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

}  // namespace

std::string SecureSolveOptions::Validate() const {
  std::ostringstream out;
  if (budget < 0) {
    out << "budget = " << budget << ": must be >= 0";
  } else if (!(distance_factor > 0.0 && distance_factor <= 1.0)) {
    out << "distance_factor = " << distance_factor << ": must be in (0, 1]";
  } else if (window_half_width < 0) {
    out << "window_half_width = " << window_half_width << ": must be >= 0";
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
  *summary = SecureSolveSummary{};
  SolverState local;
  SolverState* current = state != nullptr ? state : &local;
  const double distance = secure.distance_factor * observation.distance;
  int counter = 0;
  for (;;) {
    Solve(options, problem, q, &summary->solver, current);
    ++summary->solves;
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
    if (summary->audit.secure) {
      summary->message = "secure";
      return;
    }
    if (static_cast<int>(summary->meetings.size()) >= secure.budget) {
      summary->message =
          "budget of " + std::to_string(secure.budget) + " meetings spent";
      return;
    }
    const auto added =
        AddMeeting(summary->audit, distance, secure, *q, problem, &counter);
    if (!added) {
      summary->message =
          "no meeting can split the remaining insecure gaps (too short, or "
          "no agent can get within reach)";
      return;
    }
    summary->meetings.push_back(*added);
    // The next solve starts from the current plan.  The ADMM state is
    // dropped: its layout is the solver's own and does not say how the new
    // meeting's block would enter it.
    *current = SolverState{};
  }
}

}  // namespace vigil

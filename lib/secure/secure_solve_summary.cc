// SecureSolveSummary's reports.
#include <cstdio>
#include <sstream>

#include "vigil/secure_solve.h"

namespace vigil {
namespace {

std::string GapEnd(int step, const char* open) {
  return step >= 0 ? std::to_string(step) : std::string(open);
}

}  // namespace

bool SecureSolveSummary::Succeeded() const {
  return solver.status == SolverStatus::kConverged && audit && audit->secure;
}

std::string SecureSolveSummary::BriefReport(const Problem& problem) const {
  std::ostringstream out;
  out << (Succeeded() ? "secure" : "NOT secure (" + message + ")") << " after "
      << meetings.size() << " added meeting"
      << (meetings.size() == 1 ? "" : "s");
  if (!reach_constraints.empty()) {
    out << " and " << reach_constraints.size() << " reach-set constraint"
        << (reach_constraints.size() == 1 ? "" : "s");
  }
  out << " (" << solves << " solve" << (solves == 1 ? "" : "s")
      << "); audit: " << (audit ? audit->BriefReport(problem) : "none")
      << "; last solve: " << solver.BriefReport();
  return out.str();
}

std::string SecureSolveSummary::MeetingsReport(const Problem& problem) const {
  std::ostringstream out;
  for (const SecureMeeting& m : meetings) {
    char distance[32];
    std::snprintf(distance, sizeof(distance), "%.4g", m.distance);
    out << m.name << ": " << problem.agent(m.agent_a).name << " and "
        << problem.agent(m.agent_b).name << " within " << distance
        << " m at some step of [" << m.window.first << ", " << m.window.last
        << "] (splits " << problem.agent(m.agent_a).name << "'s gap "
        << GapEnd(m.gap_from, "start") << "-" << GapEnd(m.gap_to, "end");
    if (!m.zone.empty()) out << " that reached " << m.zone;
    out << ")\n";
  }
  return out.str();
}

}  // namespace vigil

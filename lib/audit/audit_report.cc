// AuditReport::BriefReport and FullReport.
#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include "vigil/audit.h"

namespace vigil {
namespace {

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

// "steps 5-15", "before step 5" (open start), "after step 15" (open end).
std::string GapSteps(const AuditBreach& breach) {
  if (breach.step_from < 0) {
    return "before step " + std::to_string(breach.step_to);
  }
  if (breach.step_to < 0) {
    return "after step " + std::to_string(breach.step_from);
  }
  return "steps " + std::to_string(breach.step_from) + "-" +
         std::to_string(breach.step_to);
}

int CountGaps(const std::vector<AuditBreach>& breaches) {
  std::set<std::tuple<int, int, int>> gaps;
  for (const AuditBreach& b : breaches) {
    gaps.insert({b.agent, b.step_from, b.step_to});
  }
  return static_cast<int>(gaps.size());
}

std::string AgentList(const Problem& problem, const std::vector<int>& agents) {
  std::string out;
  for (int a : agents) {
    if (!out.empty()) out += ", ";
    out += problem.agent(a).name;
  }
  return out;
}

}  // namespace

std::string AuditReport::BriefReport(const Problem& problem) const {
  if (secure) return "secure";
  std::string out = "insecure: ";
  if (!breaches.empty()) {
    const int gaps = CountGaps(breaches);
    const AuditBreach& worst = breaches.front();
    out += std::to_string(gaps) + (gaps == 1 ? " gap reaches" : " gaps reach") +
           " protected zones; worst agent " + problem.agent(worst.agent).name +
           " " + GapSteps(worst) + " reaches zone " + worst.zone +
           " by depth " + Number(worst.depth) + " m";
  }
  if (!never_observed.empty()) {
    if (!breaches.empty()) out += "; ";
    out += std::to_string(never_observed.size()) +
           (never_observed.size() == 1 ? " agent" : " agents") +
           " never observed (" + AgentList(problem, never_observed) + ")";
  }
  return out;
}

std::string AuditReport::FullReport(const Problem& problem) const {
  std::ostringstream out;
  out << "audit: " << BriefReport(problem) << "\n";
  size_t name_width = 5;
  for (const Agent& agent : problem.agents()) {
    name_width = std::max(name_width, agent.name.size());
  }
  out << "observed steps:\n";
  for (size_t a = 0; a < observed_steps.size(); ++a) {
    out << "  " << problem.agent(static_cast<int>(a)).name << ":";
    if (observed_steps[a].empty()) out << " none";
    for (int step : observed_steps[a]) out << " " << step;
    out << "\n";
  }
  if (breaches.empty()) {
    if (closest) {
      out << "closest: agent " << problem.agent(closest->agent).name << " "
          << GapSteps(*closest) << " zone " << closest->zone << ", "
          << Number(-closest->depth) << " m to spare\n";
    }
    return out.str();
  }
  size_t zone_width = 4;
  for (const AuditBreach& b : breaches) {
    zone_width = std::max(zone_width, b.zone.size());
  }
  const auto row = [&](const std::string& agent, const std::string& gap,
                       const std::string& zone, const std::string& depth) {
    out << "  " << std::left << std::setw(static_cast<int>(name_width)) << agent
        << "  " << std::setw(18) << gap << "  "
        << std::setw(static_cast<int>(zone_width)) << zone << "  " << depth
        << "\n";
  };
  out << "breaches (deepest first):\n";
  row("agent", "gap", "zone", "depth (m)");
  for (const AuditBreach& b : breaches) {
    row(problem.agent(b.agent).name, GapSteps(b), b.zone, Number(b.depth));
  }
  return out.str();
}

}  // namespace vigil

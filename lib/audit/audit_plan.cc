// AuditPlan: observation gaps against protected zones.
#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "audit/detour_kernel.h"
#include "audit/observation_schedule.h"
#include "vigil/audit.h"

namespace vigil {
namespace {

void CheckInputs(const Problem& problem, const Trajectory& q,
                 const ObservationModel& observation,
                 const std::vector<ProtectedZone>& zones) {
  if (q.num_agents() != problem.num_agents() ||
      q.horizon() != problem.horizon() ||
      q.dimension() != problem.dimension()) {
    throw ProblemError(
        "audit: the plan's shape (" + std::to_string(q.num_agents()) +
        " agents, T = " + std::to_string(q.horizon()) + ", dimension " +
        std::to_string(q.dimension()) + ") does not match the problem's");
  }
  if (!std::isfinite(observation.distance) || !(observation.distance > 0.0)) {
    throw ProblemError("audit: observation distance = " +
                       std::to_string(observation.distance) +
                       ": must be finite and positive");
  }
  for (const ProtectedZone& zone : zones) {
    if (zone.zone.dimension() != problem.dimension()) {
      throw ProblemError(
          "audit: protected zone '" + zone.name + "' has dimension " +
          std::to_string(zone.zone.dimension()) + ", the problem " +
          std::to_string(problem.dimension()));
    }
  }
  for (int a = 0; a < q.num_agents(); ++a) {
    for (int j = 0; j <= q.horizon(); ++j) {
      if (!q.position(a, j).allFinite()) {
        throw ProblemError("audit: agent '" + problem.agent(a).name +
                           "' has a non-finite position at step " +
                           std::to_string(j));
      }
    }
  }
}

// Shortest detour length from q(agent, first) to q(agent, last) through the
// zone, with the allocation-free kernel (this runs per gap and zone).
double DetourLength(const ConvexZone& zone, const Trajectory& q, int agent,
                    int first, int last) {
  if (q.dimension() == 2) {
    using Vec = internal::DetourVector<2>;
    return internal::SolveDetour<2>(zone,
                                    Eigen::Map<const Vec>(q.at(agent, first)),
                                    Eigen::Map<const Vec>(q.at(agent, last)))
        .length;
  }
  using Vec = internal::DetourVector<3>;
  return internal::SolveDetour<3>(zone,
                                  Eigen::Map<const Vec>(q.at(agent, first)),
                                  Eigen::Map<const Vec>(q.at(agent, last)))
      .length;
}

// Appends a breach of `agent`'s gap for each zone its reach set meets, and
// updates the closest pair.
// Closed gap (both steps >= 0): E = {x : |x - p1| + |x - p2| <= budget};
// open gap (one step -1): the ball of radius budget around the observed
// position, i.e. the same with p1 = p2 and twice the budget.
void CheckGap(const Trajectory& q, int agent, int step_from, int step_to,
              double budget, const std::vector<ProtectedZone>& zones,
              AuditReport* report) {
  const int first = step_from >= 0 ? step_from : step_to;
  const int last = step_to >= 0 ? step_to : step_from;
  const bool open = step_from < 0 || step_to < 0;
  for (const ProtectedZone& zone : zones) {
    const double detour = DetourLength(zone.zone, q, agent, first, last);
    // Open: budget - distance to the zone = budget - detour(p, p) / 2.
    const double depth = open ? budget - 0.5 * detour : budget - detour;
    const AuditBreach pair{agent, step_from, step_to, zone.name, depth};
    if (!report->closest || depth > report->closest->depth) {
      report->closest = pair;
    }
    // Zones are open sets: touching the boundary (depth 0) is no breach.
    if (depth > 0.0) report->breaches.push_back(pair);
  }
}

void AuditAgent(const Problem& problem, const Trajectory& q, int agent,
                const std::vector<int>& steps,
                const std::vector<ProtectedZone>& zones, AuditReport* report) {
  if (steps.empty()) {
    report->never_observed.push_back(agent);
    return;
  }
  const double v = problem.max_step(agent);
  const int horizon = q.horizon();
  if (steps.front() > 0) {
    CheckGap(q, agent, -1, steps.front(), v * steps.front(), zones, report);
  }
  for (size_t i = 1; i < steps.size(); ++i) {
    CheckGap(q, agent, steps[i - 1], steps[i], v * (steps[i] - steps[i - 1]),
             zones, report);
  }
  if (steps.back() < horizon) {
    CheckGap(q, agent, steps.back(), -1, v * (horizon - steps.back()), zones,
             report);
  }
}

}  // namespace

AuditReport AuditPlan(const Problem& problem, const Trajectory& q,
                      const ObservationModel& observation,
                      const std::vector<ProtectedZone>& zones) {
  CheckInputs(problem, q, observation, zones);
  AuditReport report;
  report.observed_steps = internal::ObservedSteps(q, observation);
  if (!zones.empty()) {
    for (int a = 0; a < q.num_agents(); ++a) {
      AuditAgent(problem, q, a, report.observed_steps[a], zones, &report);
    }
  }
  std::sort(report.breaches.begin(), report.breaches.end(),
            [](const AuditBreach& x, const AuditBreach& y) {
              return std::tie(y.depth, x.agent, x.step_from, x.zone) <
                     std::tie(x.depth, y.agent, y.step_from, y.zone);
            });
  // Among equal depths, the same pair as the sorted list's first.
  if (!report.breaches.empty()) report.closest = report.breaches.front();
  report.secure = report.breaches.empty() && report.never_observed.empty();
  return report;
}

}  // namespace vigil

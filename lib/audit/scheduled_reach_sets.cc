// Scheduled observations and the reach-set constraints of their gaps.
#include <algorithm>
#include <string>
#include <vector>

#include "constraints/builtin_kind.h"
#include "vigil/constraints.h"
#include "vigil/reach_set_constraint.h"

namespace vigil {
namespace {

void SortUnique(std::vector<int>* steps) {
  std::sort(steps->begin(), steps->end());
  steps->erase(std::unique(steps->begin(), steps->end()), steps->end());
}

// True when `problem` already has the reach set `name` of agent's gap
// (from, to) (a repeated call); throws when another constraint holds the
// name, since skipping it would leave the gap unguarded.
bool HasGapReachSet(const Problem& problem, const std::string& name, int agent,
                    int from, int to) {
  const Constraint* existing = problem.FindConstraint(name);
  if (existing == nullptr) return false;
  const auto* reach = internal::KindIf<ReachSetSpec>(*existing);
  if (reach == nullptr || reach->agent() != agent ||
      reach->step_from() != from || reach->step_to() != to) {
    throw ProblemError(
        std::string("reach constraint '")
            .append(name)
            .append("': the name is taken by a constraint of "
                    "type '")
            .append(existing->type())
            .append("' that does not guard this gap; rename it"));
  }
  return true;
}

}  // namespace

std::vector<std::vector<int>> ScheduledObservations(
    const Problem& problem, const ObservationModel& observation,
    double tolerance) {
  std::vector<std::vector<int>> steps(problem.num_agents());
  for (std::vector<int>& s : steps) {
    if (observation.start_checkpoint) s.push_back(0);
    if (observation.goal_checkpoint) s.push_back(problem.horizon());
  }
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const auto* meeting = internal::KindIf<MeetingSpec>(problem.constraint(c));
    if (meeting == nullptr ||
        meeting->window().first != meeting->window().last ||
        !(meeting->distance() + tolerance <= observation.distance)) {
      continue;
    }
    steps[meeting->agent_a()].push_back(meeting->window().first);
    steps[meeting->agent_b()].push_back(meeting->window().first);
  }
  for (std::vector<int>& s : steps) SortUnique(&s);
  return steps;
}

std::vector<ReachSetConstraint*> AddScheduledReachSets(
    Problem* problem, const ObservationModel& observation,
    const std::vector<ProtectedZone>& zones, double margin, double tolerance,
    const std::string& prefix) {
  const std::vector<std::vector<int>> steps =
      ScheduledObservations(*problem, observation, tolerance);
  std::vector<ReachSetConstraint*> added;
  for (int a = 0; a < problem->num_agents(); ++a) {
    for (size_t i = 1; i < steps[a].size(); ++i) {
      const int from = steps[a][i - 1], to = steps[a][i];
      const std::string name = prefix + "/" + problem->agent(a).name + "/" +
                               std::to_string(from) + "-" + std::to_string(to);
      if (HasGapReachSet(*problem, name, a, from, to)) continue;
      added.push_back(
          &AddReachSetConstraint(problem, name, a, from, to, zones, margin));
    }
  }
  return added;
}

}  // namespace vigil

// When each agent is observed in a plan.
#ifndef VIGIL_AUDIT_OBSERVATION_SCHEDULE_H_
#define VIGIL_AUDIT_OBSERVATION_SCHEDULE_H_

#include <vector>

#include "vigil/audit.h"
#include "vigil/trajectory.h"

namespace vigil::internal {

// Per agent, the ascending steps at which another agent is within
// observation.distance of it (|q_a(t) - q_b(t)| <= distance), plus 0 and T
// when they are checkpoints.  Each step sorts the agents by their first
// coordinate and sweeps a window of width `distance`: O(n log n) per step
// for spread-out agents.  Non-finite positions observe nothing.
std::vector<std::vector<int>> ObservedSteps(
    const Trajectory& q, const ObservationModel& observation);

}  // namespace vigil::internal

#endif  // VIGIL_AUDIT_OBSERVATION_SCHEDULE_H_

// AuditScenario: the audit under a scenario's own security model.
#include "vigil/audit.h"
#include "vigil/secure_solve.h"

namespace vigil {

std::optional<AuditReport> AuditScenario(const Scenario& scenario,
                                         const Trajectory& q) {
  if (!scenario.observation) return std::nullopt;
  return AuditPlan(scenario.problem, q, *scenario.observation,
                   scenario.protected_zones);
}

}  // namespace vigil

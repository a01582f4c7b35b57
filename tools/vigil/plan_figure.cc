#include "plan_figure.h"

#include <cstdio>

#include "io/printable_text.h"
#include "vigil/render.h"

namespace vigil::cli {

void WritePlanFigure(const Scenario& scenario, const Plan& plan,
                     const Trajectory& q, bool animate,
                     const AuditReport* audit, const std::string& path) {
  RenderOptions options;
  options.title = scenario.name;
  if (!plan.status.empty()) {
    options.title += ": " + plan.status + ", " +
                     std::to_string(plan.iterations) + " iterations";
  }
  if (plan.information) {
    char range[96];
    std::snprintf(range, sizeof(range), ", information %.2f..%.2f",
                  plan.information->min, plan.information->max);
    options.title += range;
  }
  if (plan.audit) {
    options.title += plan.audit->secure ? ", secure" : ", INSECURE";
    if (!plan.secure_meetings.empty()) {
      options.title += " (" + std::to_string(plan.secure_meetings.size()) +
                       " meetings added)";
    }
  }
  options.dt = scenario.dt;
  options.animate = animate;
  for (const ProtectedZone& zone : scenario.protected_zones) {
    options.protected_zones.push_back(zone.name);
  }
  if (audit != nullptr) options.audit = *audit;
  // No character that XML forbids reaches the file, whatever the names.
  WriteFileAtomically(
      path, internal::XmlSafeText(RenderSvg(scenario.problem, q, options)));
}

}  // namespace vigil::cli

// The figure of a plan for its scenario, shared by `solve --svg` and
// `render`.
#ifndef VIGIL_TOOLS_VIGIL_PLAN_FIGURE_H_
#define VIGIL_TOOLS_VIGIL_PLAN_FIGURE_H_

#include <string>

#include "vigil/audit.h"
#include "vigil/plan.h"
#include "vigil/scenario.h"

namespace vigil::cli {

// Title: scenario name, status and iterations when known, the
// information range, and the audit verdict when the plan has one.  Protected
// zones are marked; with `audit`, the reach sets of its breaches are drawn.
// Written atomically.
void WritePlanFigure(const Scenario& scenario, const Plan& plan,
                     const Trajectory& q, bool animate,
                     const AuditReport* audit, const std::string& path);

}  // namespace vigil::cli

#endif  // VIGIL_TOOLS_VIGIL_PLAN_FIGURE_H_

// Reach-set constraints: how far the unobserved reach set of the scheduled
// interval extends into each protected zone (grown by the margin).
//
// This measure shares its geometry with the constraint: both call
// ShortestDetourThrough, the exact kernel of lib/audit, which its own tests
// check against brute-force sampling of the zone.  It reads only the
// constraint's parameters (agent, steps, travel bound, zones, margin), not
// its D(q) or projection.  A zone that is empty once grown has an infinite
// detour and adds nothing (the constraint gives it no term).
#include <algorithm>
#include <cmath>
#include <string>

#include "verify/measures.h"
#include "vigil/audit.h"

namespace vigil::internal {

ConstraintViolation Measure(const MeasureContext& ctx, const ReachSetSpec& c) {
  ConstraintViolation row;
  const int a = c.agent, t1 = c.step_from, t2 = c.step_to;
  for (int step : {t1, t2}) {
    if (!ctx.finite(a, step)) {
      ctx.SetNonFinite(a, step, &row);
      return row;
    }
  }
  const double budget = c.max_step * (t2 - t1);
  const Eigen::VectorXd p1 = ctx.q().position(a, t1);
  const Eigen::VectorXd p2 = ctx.q().position(a, t2);
  std::string worst_zone;
  for (const ProtectedZone& zone : c.zones) {
    const double detour =
        ShortestDetourThrough(zone.zone.Inflated(c.margin), p1, p2).length;
    const double excess = std::max(0.0, budget - detour);
    if (excess > row.violation) {
      row.violation = excess;
      worst_zone = zone.name;
    }
  }
  row.agent = a;
  row.step = t1;
  const std::string gap = "'" + ctx.agent_name(a) + "' steps " +
                          std::to_string(t1) + "-" + std::to_string(t2) +
                          " (budget " + FormatNumber(budget) + ", margin " +
                          FormatNumber(c.margin) + ")";
  row.detail = worst_zone.empty()
                   ? "reach set of " + gap + " clear of every zone"
                   : "reach set of " + gap + " reaches zone '" + worst_zone +
                         "': detour " + FormatNumber(row.violation) + " short";
  return row;
}

}  // namespace vigil::internal

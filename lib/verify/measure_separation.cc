// Separation: closest approach of every pair of agents, segments included.
#include <algorithm>

#include "verify/measures.h"
#include "verify/separation_sweep.h"

namespace vigil::internal {

ConstraintViolation Measure(const MeasureContext& ctx,
                            const SeparationSpec& c) {
  ConstraintViolation row;
  if (ctx.SetFirstNonFinite(&row)) return row;
  SeparationSweep sweep;
  const PairApproach closest = sweep.Closest(ctx.q(), c.distance);
  row.violation = std::max(0.0, c.distance - closest.distance);
  if (closest.agent_a < 0 || row.violation == 0.0) {
    row.detail = "every pair at least " + FormatNumber(c.distance) + " apart";
    return row;
  }
  row.agent = closest.agent_a;
  row.step = closest.step;
  row.detail =
      "'" + ctx.agent_name(closest.agent_a) + "' and '" +
      ctx.agent_name(closest.agent_b) + "' " + FormatNumber(closest.distance) +
      " apart on segment " + std::to_string(closest.step) + "->" +
      std::to_string(closest.step + 1) + " at s=" + FormatNumber(closest.s) +
      " (distance " + FormatNumber(c.distance) + ")";
  return row;
}

}  // namespace vigil::internal

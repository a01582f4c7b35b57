// Zones: penetration of positions and segments into the inflated zone.
#include "verify/measures.h"
#include "verify/zone_penetration.h"

namespace vigil::internal {

ConstraintViolation MeasureZone(const MeasureContext& ctx,
                                const ZoneConstraint& c) {
  ConstraintViolation row;
  for (int a = 0; a < ctx.num_agents(); ++a) {
    if (const int bad = ctx.FirstNonFinite(a, 0, ctx.horizon()); bad >= 0) {
      ctx.SetNonFinite(a, bad, &row);
      return row;
    }
  }
  const bool segments = c.options().segments && ctx.horizon() > 0;
  ZonePenetration zone(c.zone().normals(), c.zone().offsets(),
                       c.options().margin);
  double s_at_worst = 0.0;
  for (int a = 0; a < ctx.num_agents(); ++a) {
    const int last = segments ? ctx.horizon() - 1 : ctx.horizon();
    for (int j = 0; j <= last; ++j) {
      const SegmentPoint depth =
          segments ? zone.Segment(ctx.q().at(a, j), ctx.q().at(a, j + 1))
                   : SegmentPoint{zone.Point(ctx.q().at(a, j)), 0.0};
      if (depth.distance > row.violation) {
        row.violation = depth.distance;
        row.agent = a;
        row.step = j;
        s_at_worst = depth.s;
      }
    }
  }
  const std::string margin =
      " (margin " + FormatNumber(c.options().margin) + ")";
  if (row.agent < 0) {
    row.detail = std::string(segments ? "no segment" : "no position") +
                 " enters the zone" + margin;
  } else if (segments) {
    row.detail = "'" + ctx.agent_name(row.agent) + "' " +
                 FormatNumber(row.violation) + " deep on segment " +
                 std::to_string(row.step) + "->" +
                 std::to_string(row.step + 1) +
                 " at s=" + FormatNumber(s_at_worst) + margin;
  } else {
    row.detail = "'" + ctx.agent_name(row.agent) + "' " +
                 FormatNumber(row.violation) + " deep at step " +
                 std::to_string(row.step) + margin;
  }
  return row;
}

}  // namespace vigil::internal

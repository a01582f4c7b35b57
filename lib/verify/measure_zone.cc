// Zones: penetration of positions and segments into the inflated zone.
#include <cstdint>
#include <vector>

#include "verify/measures.h"
#include "verify/zone_penetration.h"

namespace vigil::internal {

ConstraintViolation Measure(const MeasureContext& ctx, const ZoneSpec& c) {
  ConstraintViolation row;
  if (ctx.SetFirstNonFinite(&row)) return row;
  const bool segments = c.options.segments && ctx.horizon() > 0;
  ZonePenetration zone(c.zone.normals(), c.zone.offsets(), c.options.margin);
  // Only segments (positions) listed in grid cells that can meet the zone
  // can penetrate it; they are measured in the order of the plain loop
  // over agents and steps, so the same one is reported.
  const SegmentGrid& grid = ctx.Grid(segments);
  std::vector<int64_t>& candidates = ctx.candidates();
  grid.Candidates([&zone](const double* lo,
                          const double* hi) { return zone.MayEnter(lo, hi); },
                  &candidates);
  double s_at_worst = 0.0;
  for (const int64_t id : candidates) {
    const int a = static_cast<int>(id / grid.items_per_agent());
    const int j = static_cast<int>(id % grid.items_per_agent());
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
  const std::string margin = " (margin " + FormatNumber(c.options.margin) + ")";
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

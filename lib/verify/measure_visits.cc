// Waypoints and meetings: "some step of the window comes close enough".
#include <algorithm>
#include <limits>

#include "verify/measures.h"
#include "verify/segment_distance.h"

namespace vigil::internal {

ConstraintViolation Measure(const MeasureContext& ctx, const WaypointSpec& c) {
  ConstraintViolation row;
  const StepWindow w = c.window;
  for (int a : c.agents) {
    if (const int bad = ctx.FirstNonFinite(a, w.first, w.last); bad >= 0) {
      ctx.SetNonFinite(a, bad, &row);
      return row;
    }
  }
  if (c.agents.empty()) {
    row.violation = std::numeric_limits<double>::infinity();
    row.detail = "no agent may visit";
    return row;
  }
  const double* point = c.point.data();
  const int m = ctx.dimension();
  double closest = std::numeric_limits<double>::infinity();
  for (int a : c.agents) {
    const int last = std::max(w.first, w.last - 1);
    for (int j = w.first; j <= last; ++j) {
      const double d =
          w.first == w.last
              ? Distance(point, ctx.q().at(a, j), m)
              : PointToSegment(point, ctx.q().at(a, j), ctx.q().at(a, j + 1), m)
                    .distance;
      if (d < closest) {
        closest = d;
        row.agent = a;
        row.step = j;
      }
    }
  }
  row.violation = std::max(0.0, closest - c.radius);
  const std::string where = w.first == w.last
                                ? "at step " + std::to_string(row.step)
                                : "on segment " + std::to_string(row.step) +
                                      "->" + std::to_string(row.step + 1);
  row.detail = "closest: '" + ctx.agent_name(row.agent) + "' " +
               FormatNumber(closest) + " from the point " + where +
               " (radius " + FormatNumber(c.radius) + ")";
  return row;
}

ConstraintViolation Measure(const MeasureContext& ctx, const MeetingSpec& c) {
  ConstraintViolation row;
  const StepWindow w = c.window;
  for (int a : {c.agents[0], c.agents[1]}) {
    if (const int bad = ctx.FirstNonFinite(a, w.first, w.last); bad >= 0) {
      ctx.SetNonFinite(a, bad, &row);
      return row;
    }
  }
  double closest = std::numeric_limits<double>::infinity();
  for (int j = w.first; j <= w.last; ++j) {
    const double d = Distance(ctx.q().at(c.agents[0], j),
                              ctx.q().at(c.agents[1], j), ctx.dimension());
    if (d < closest) {
      closest = d;
      row.step = j;
    }
  }
  row.agent = c.agents[0];
  row.violation = std::max(0.0, closest - c.distance);
  row.detail = "closest: '" + ctx.agent_name(c.agents[0]) + "' and '" +
               ctx.agent_name(c.agents[1]) + "' " + FormatNumber(closest) +
               " apart at step " + std::to_string(row.step) + " (distance " +
               FormatNumber(c.distance) + ")";
  return row;
}

}  // namespace vigil::internal

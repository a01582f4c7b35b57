// Fixed starts and goals, and travel bounds.
#include <algorithm>

#include "verify/measures.h"
#include "verify/segment_distance.h"

namespace vigil::internal {
namespace {

ConstraintViolation MeasureFixed(const MeasureContext& ctx, int agent, int step,
                                 const Eigen::VectorXd& target,
                                 const std::string& what) {
  ConstraintViolation row;
  row.name = what + "/" + ctx.agent_name(agent);
  row.type = "fixed";
  if (!ctx.finite(agent, step)) {
    ctx.SetNonFinite(agent, step, &row);
    return row;
  }
  row.agent = agent;
  row.step = step;
  row.violation =
      Distance(ctx.q().at(agent, step), target.data(), ctx.dimension());
  row.detail = row.violation > 0.0
                   ? "step " + std::to_string(step) + " is " +
                         FormatNumber(row.violation) + " from the fixed " + what
                   : "at the fixed " + what;
  return row;
}

}  // namespace

ConstraintViolation MeasureStart(const MeasureContext& ctx, int agent) {
  return MeasureFixed(ctx, agent, 0, ctx.problem().agent(agent).start, "start");
}

ConstraintViolation MeasureGoal(const MeasureContext& ctx, int agent) {
  return MeasureFixed(ctx, agent, ctx.horizon(),
                      *ctx.problem().agent(agent).goal, "goal");
}

ConstraintViolation Measure(const MeasureContext& ctx,
                            const TravelBoundSpec& c) {
  ConstraintViolation row;
  const int a = c.agent;
  if (const int bad = ctx.FirstNonFinite(a, 0, ctx.horizon()); bad >= 0) {
    ctx.SetNonFinite(a, bad, &row);
    return row;
  }
  double longest = -1.0;
  for (int j = 1; j <= ctx.horizon(); ++j) {
    const double length =
        Distance(ctx.q().at(a, j - 1), ctx.q().at(a, j), ctx.dimension());
    if (length > longest) {
      longest = length;
      row.step = j;
    }
  }
  row.agent = a;
  row.violation = std::max(0.0, longest - c.max_step);
  row.detail = "longest step of '" + ctx.agent_name(a) + "' " +
               FormatNumber(longest) + " (into step " +
               std::to_string(row.step) + ", bound " +
               FormatNumber(c.max_step) + ")";
  return row;
}

}  // namespace vigil::internal

// Keep-in boxes: Euclidean distance of each position outside the box.
#include <algorithm>
#include <cmath>

#include "verify/measures.h"

namespace vigil::internal {

ConstraintViolation Measure(const MeasureContext& ctx, const BoundsSpec& c) {
  ConstraintViolation row;
  const int m = ctx.dimension();
  if (ctx.SetFirstNonFinite(&row)) return row;
  for (int a = 0; a < ctx.num_agents(); ++a) {
    for (int j = 0; j <= ctx.horizon(); ++j) {
      const double* p = ctx.q().at(a, j);
      double sum = 0.0;
      for (int i = 0; i < m; ++i) {
        const double out = std::max({0.0, c.min[i] - p[i], p[i] - c.max[i]});
        sum += out * out;
      }
      const double outside = std::sqrt(sum);
      if (outside > row.violation) {
        row.violation = outside;
        row.agent = a;
        row.step = j;
      }
    }
  }
  row.detail = row.agent < 0
                   ? "every position inside"
                   : "'" + ctx.agent_name(row.agent) + "' " +
                         FormatNumber(row.violation) + " outside at step " +
                         std::to_string(row.step);
  return row;
}

}  // namespace vigil::internal

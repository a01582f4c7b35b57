// Constraint types the verifier does not know: |D(q) - Project(D(q))|.
#include <cmath>
#include <limits>
#include <vector>

#include "verify/measures.h"

namespace vigil::internal {

ConstraintViolation MeasureByOwnProjection(const MeasureContext& ctx,
                                           const Constraint& c) {
  ConstraintViolation row;
  const int m = ctx.dimension();
  std::vector<double> d(c.num_rows()), z(c.num_rows()), x;
  for (int t = 0; t < c.num_terms(); ++t) {
    x.clear();
    for (const PositionRef& p : c.term_stencil(t)) {
      if (!ctx.finite(p.agent, p.step)) {
        ctx.SetNonFinite(p.agent, p.step, &row);
        return row;
      }
      const double* position = ctx.q().at(p.agent, p.step);
      x.insert(x.end(), position, position + m);
    }
    c.EvaluateTerm(t, x.data(), d.data() + c.row_offset(t), nullptr);
  }
  c.Project(d.data(), z.data());
  // The whole residual, and the term contributing most (for "where").
  double total = 0.0, worst_term = -1.0;
  for (int t = 0; t < c.num_terms(); ++t) {
    double term = 0.0;
    for (int r = c.row_offset(t); r < c.row_offset(t + 1); ++r) {
      term += (d[r] - z[r]) * (d[r] - z[r]);
    }
    total += term;
    if (term > worst_term && term > 0.0 && !c.term_stencil(t).empty()) {
      worst_term = term;
      row.agent = c.term_stencil(t)[0].agent;
      row.step = c.term_stencil(t)[0].step;
    }
  }
  row.violation = std::isfinite(total)
                      ? std::sqrt(total)
                      : std::numeric_limits<double>::infinity();
  row.detail = "measured by the constraint's own D and projection";
  return row;
}

}  // namespace vigil::internal

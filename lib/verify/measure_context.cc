#include "verify/measure_context.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace vigil::internal {

MeasureContext::MeasureContext(const Problem& problem, const Trajectory& q)
    : problem_(problem), q_(q) {
  if (q.num_agents() != problem.num_agents() ||
      q.horizon() != problem.horizon() ||
      q.dimension() != problem.dimension()) {
    throw ProblemError(
        "Verify: trajectory shape (" + std::to_string(q.num_agents()) +
        " agents, horizon " + std::to_string(q.horizon()) + ", dimension " +
        std::to_string(q.dimension()) + ") does not match the problem");
  }
  finite_.resize(static_cast<size_t>(num_agents()) * (horizon() + 1));
  for (int a = 0; a < num_agents(); ++a) {
    for (int j = 0; j <= horizon(); ++j) {
      bool ok = true;
      for (int i = 0; i < dimension(); ++i)
        ok = ok && std::isfinite(q.at(a, j)[i]);
      finite_[static_cast<size_t>(a) * (horizon() + 1) + j] = ok;
      if (!ok && first_bad_agent_ < 0) {
        first_bad_agent_ = a;
        first_bad_step_ = j;
      }
    }
  }
}

bool MeasureContext::SetFirstNonFinite(ConstraintViolation* row) const {
  if (first_bad_agent_ < 0) return false;
  SetNonFinite(first_bad_agent_, first_bad_step_, row);
  return true;
}

int MeasureContext::FirstNonFinite(int agent, int first, int last) const {
  for (int j = first; j <= last; ++j) {
    if (!finite(agent, j)) return j;
  }
  return -1;
}

void MeasureContext::SetNonFinite(int agent, int step,
                                  ConstraintViolation* row) const {
  row->violation = std::numeric_limits<double>::infinity();
  row->agent = agent;
  row->step = step;
  row->detail = "non-finite position of '" + agent_name(agent) + "' at step " +
                std::to_string(step);
}

const SegmentGrid& MeasureContext::Grid(bool segments) const {
  std::unique_ptr<SegmentGrid>& grid = grids_[segments ? 1 : 0];
  if (!grid) grid = std::make_unique<SegmentGrid>(q_, segments);
  return *grid;
}

std::string FormatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

}  // namespace vigil::internal

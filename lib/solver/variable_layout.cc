#include "solver/variable_layout.h"

namespace vigil::internal {

VariableLayout::VariableLayout(const Problem& problem)
    : problem_(&problem),
      dimension_(problem.dimension()),
      num_variables_(problem.num_variables()) {
  const Trajectory shape = problem.NewTrajectory();
  trajectory_offsets_.reserve(num_variables_ / dimension_);
  for (int a = 0; a < problem.num_agents(); ++a) {
    for (int j = 0; j <= problem.horizon(); ++j) {
      if (problem.VariableIndex(a, j) >= 0) {
        trajectory_offsets_.push_back(shape.Offset(a, j));
      }
    }
  }
}

void VariableLayout::Gather(const Trajectory& q, double* x) const {
  GatherVector(q.data().data(), x);
}

void VariableLayout::GatherVector(const double* trajectory_layout,
                                  double* x) const {
  for (int p = 0; p < num_free_positions(); ++p) {
    const double* src = trajectory_layout + trajectory_offsets_[p];
    for (int c = 0; c < dimension_; ++c) x[p * dimension_ + c] = src[c];
  }
}

void VariableLayout::Scatter(const double* x, Trajectory* q) const {
  double* data = q->data().data();
  for (int p = 0; p < num_free_positions(); ++p) {
    double* dst = data + trajectory_offsets_[p];
    for (int c = 0; c < dimension_; ++c) dst[c] = x[p * dimension_ + c];
  }
}

}  // namespace vigil::internal

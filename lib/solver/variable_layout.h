// The free positions of a problem as one vector x of optimisation variables.
#ifndef VIGIL_SOLVER_VARIABLE_LAYOUT_H_
#define VIGIL_SOLVER_VARIABLE_LAYOUT_H_

#include <vector>

#include "vigil/problem.h"
#include "vigil/trajectory.h"

namespace vigil::internal {

// x holds the free positions in Problem::VariableIndex order (agent-major,
// then step); fixed starts and goals are constants and have no column.
class VariableLayout {
 public:
  explicit VariableLayout(const Problem& problem);

  int num_variables() const { return num_variables_; }
  int dimension() const { return dimension_; }
  int num_free_positions() const {
    return static_cast<int>(trajectory_offsets_.size());
  }
  // Offset in Trajectory::data() of free position p (column p * dimension).
  size_t trajectory_offset(int p) const { return trajectory_offsets_[p]; }
  // Column of the first coordinate of (agent, step); -1 when fixed.
  int Column(int agent, int step) const {
    return problem_->VariableIndex(agent, step);
  }

  // x <- the free positions of q.
  void Gather(const Trajectory& q, double* x) const;
  // Free positions of q <- x (fixed positions untouched).
  void Scatter(const double* x, Trajectory* q) const;
  // x <- the free entries of a vector in trajectory layout.
  void GatherVector(const double* trajectory_layout, double* x) const;

 private:
  const Problem* problem_;
  int dimension_;
  int num_variables_;
  std::vector<size_t> trajectory_offsets_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_VARIABLE_LAYOUT_H_

// Trajectory storage: one contiguous array of positions.
#ifndef VIGIL_TRAJECTORY_H_
#define VIGIL_TRAJECTORY_H_

#include <Eigen/Core>
#include <cassert>
#include <vector>

namespace vigil {

// Positions of n agents at steps 0..T in dimension m (2 or 3).
//
// Layout (documented and stable): agent-major, then step, then coordinate:
//   data()[(agent * (T + 1) + step) * m + coordinate].
// Fixed starts and goals are stored too, so agent a's positions are the
// contiguous block of (T + 1) * m doubles starting at Offset(a, 0).
class Trajectory {
 public:
  Trajectory() = default;
  Trajectory(int num_agents, int horizon, int dimension)
      : num_agents_(num_agents),
        horizon_(horizon),
        dimension_(dimension),
        data_(static_cast<size_t>(num_agents) * (horizon + 1) * dimension,
              0.0) {}

  int num_agents() const { return num_agents_; }
  int horizon() const { return horizon_; }  // T: last step index.
  int dimension() const { return dimension_; }
  int num_steps() const { return horizon_ + 1; }

  // Index of the first coordinate of (agent, step) in data().
  size_t Offset(int agent, int step) const {
    assert(agent >= 0 && agent < num_agents_ && step >= 0 && step <= horizon_);
    return (static_cast<size_t>(agent) * (horizon_ + 1) + step) * dimension_;
  }
  const double* at(int agent, int step) const {
    return data_.data() + Offset(agent, step);
  }
  double* at(int agent, int step) { return data_.data() + Offset(agent, step); }

  Eigen::Map<const Eigen::VectorXd> position(int agent, int step) const {
    return Eigen::Map<const Eigen::VectorXd>(at(agent, step), dimension_);
  }
  Eigen::Map<Eigen::VectorXd> position(int agent, int step) {
    return Eigen::Map<Eigen::VectorXd>(at(agent, step), dimension_);
  }

  const std::vector<double>& data() const { return data_; }
  std::vector<double>& data() { return data_; }

  bool SameShape(const Trajectory& other) const {
    return num_agents_ == other.num_agents_ && horizon_ == other.horizon_ &&
           dimension_ == other.dimension_;
  }
  // Same shape and positions.
  bool operator==(const Trajectory&) const = default;

 private:
  int num_agents_ = 0;
  int horizon_ = 0;
  int dimension_ = 2;
  std::vector<double> data_;
};

}  // namespace vigil

#endif  // VIGIL_TRAJECTORY_H_

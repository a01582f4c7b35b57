#include <algorithm>
#include <array>

#include "constraints/argument_checks.h"
#include "constraints/dimension_dispatch.h"
#include "constraints/point_segment_distance.h"
#include "vigil/constraints.h"

namespace vigil {
namespace {

// |q - point| for the position x.
template <int kDim>
struct PointDistance {
  const double* point;
  template <typename T>
  void operator()(const T* x, T* d) const {
    T diff[kDim];
    for (int i = 0; i < kDim; ++i) diff[i] = x[i] - point[i];
    d[0] = internal::GuardedNorm<kDim>(diff);
  }
};

// Distance from the point to the segment x = [q_j, q_{j+1}].
template <int kDim>
struct SegmentDistance {
  const double* point;
  template <typename T>
  void operator()(const T* x, T* d) const {
    T p[kDim];
    for (int i = 0; i < kDim; ++i) p[i] = T(point[i]);
    d[0] = internal::PointSegmentDistance<kDim>(x, x + kDim, p);
  }
};

}  // namespace

WaypointConstraint::WaypointConstraint(std::string name, Eigen::VectorXd point,
                                       double radius, StepWindow window,
                                       std::vector<int> agents)
    : Constraint(std::move(name),
                 internal::CheckedDimension(static_cast<int>(point.size()),
                                            "waypoint point")),
      point_(std::move(point)),
      radius_(internal::CheckedValue(radius, 0.0, false, "waypoint radius")),
      window_(internal::CheckedWindow(window, "waypoint")),
      agents_(std::move(agents)) {
  for (int a : agents_) {
    if (window_.first == window_.last) {
      const std::array<PositionRef, 1> stencil = {
          PositionRef{a, window_.first}};
      AddTerm(stencil, 1);
      continue;
    }
    for (int j = window_.first; j < window_.last; ++j) {
      const std::array<PositionRef, 2> stencil = {PositionRef{a, j},
                                                  PositionRef{a, j + 1}};
      AddTerm(stencil, 1);
    }
  }
}

void WaypointConstraint::EvaluateTerm(int /*t*/, const double* x, double* d,
                                      double* jacobian) const {
  if (window_.first == window_.last) {
    internal::EvaluateForDimension<PointDistance, 1, 0>(
        dimension(), x, d, jacobian, point_.data());
  } else {
    internal::EvaluateForDimension<SegmentDistance, 2, 0>(
        dimension(), x, d, jacobian, point_.data());
  }
}

// Z is the union of the half-spaces {d_t <= radius}; the nearest point of a
// union is the nearest over its members, and only the term with the least
// d_t - radius needs to move.
void WaypointConstraint::Project(const double* v, double* z) const {
  const int rows = num_rows();
  if (z != v) std::copy(v, v + rows, z);
  if (rows == 0) return;
  const int closest = static_cast<int>(std::min_element(z, z + rows) - z);
  z[closest] = std::min(z[closest], radius_);
}

}  // namespace vigil

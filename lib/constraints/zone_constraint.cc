#include <algorithm>
#include <array>
#include <stdexcept>

#include "constraints/argument_checks.h"
#include "constraints/dimension_dispatch.h"
#include "constraints/zone_depth.h"
#include "vigil/constraints.h"

namespace vigil {
namespace {

// Deepest penetration of the segment x = [q_j, q_{j+1}].
template <int kDim>
struct SegmentZoneDepth {
  const internal::FlatZone& zone;
  template <typename T>
  void operator()(const T* x, T* d) const {
    d[0] = internal::SegmentDepth<kDim>(zone, x, x + kDim);
  }
};

// Depth of the position x.
template <int kDim>
struct PositionZoneDepth {
  const internal::FlatZone& zone;
  template <typename T>
  void operator()(const T* x, T* d) const {
    d[0] = internal::PointDepth<kDim>(zone, x);
  }
};

}  // namespace

ZoneConstraint::ZoneConstraint(std::string name, ConvexZone zone,
                               int num_agents, int horizon, ZoneOptions options)
    : SeparableConstraint(std::move(name), zone.dimension()),
      zone_(std::move(zone)),
      options_(options) {
  internal::CheckedValue(options_.margin, 0.0, false, "zone margin");
  if (zone_.num_faces() == 0) {
    throw std::invalid_argument("zone '" + this->name() + "': no faces");
  }
  for (const Eigen::VectorXd& n : zone_.normals()) {
    normals_flat_.insert(normals_flat_.end(), n.data(), n.data() + n.size());
  }
  for (int a = 0; a < num_agents; ++a) {
    if (options_.segments) {
      for (int j = 0; j < horizon; ++j) {
        const std::array<PositionRef, 2> stencil = {PositionRef{a, j},
                                                    PositionRef{a, j + 1}};
        AddTerm(stencil, 1);
      }
    } else {
      for (int j = 0; j <= horizon; ++j) {
        const std::array<PositionRef, 1> stencil = {PositionRef{a, j}};
        AddTerm(stencil, 1);
      }
    }
  }
}

void ZoneConstraint::EvaluateTerm(int /*t*/, const double* x, double* d,
                                  double* jacobian) const {
  const internal::FlatZone zone{normals_flat_.data(), zone_.offsets().data(),
                                zone_.num_faces()};
  if (options_.segments) {
    internal::EvaluateForDimension<SegmentZoneDepth, 2, 0>(dimension(), x, d,
                                                           jacobian, zone);
  } else {
    internal::EvaluateForDimension<PositionZoneDepth, 1, 0>(dimension(), x, d,
                                                            jacobian, zone);
  }
}

void ZoneConstraint::ProjectTerm(int /*t*/, const double* v, double* z) const {
  z[0] = std::min(v[0], -options_.margin);
}

}  // namespace vigil

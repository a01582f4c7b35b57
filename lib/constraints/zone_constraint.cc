#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "constraints/argument_checks.h"
#include "constraints/dimension_dispatch.h"
#include "constraints/zone_bounding_box.h"
#include "constraints/zone_depth.h"
#include "vigil/constraints.h"
#include "vigil/trajectory.h"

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

// b_k - n_k . p for the runtime dimension.
double FaceDepthAt(const internal::FlatZone& zone, int dim, int k,
                   const double* p) {
  double depth = zone.offsets[k];
  for (int i = 0; i < dim; ++i) depth -= zone.normals[k * dim + i] * p[i];
  return depth;
}

// Deepest penetration of the segment [a, b] (a == b: of the point), on
// doubles, as the terms compute it.
double UnitDepth(const internal::FlatZone& zone, int dim, const double* a,
                 const double* b) {
  const internal::SegmentDepthPlan plan =
      internal::PlanSegmentDepth(zone, dim, a, b);
  double p[3];
  for (int i = 0; i < dim; ++i) p[i] = (1.0 - plan.s) * a[i] + plan.s * b[i];
  const double depth = FaceDepthAt(zone, dim, plan.face, p);
  if (plan.other_face < 0) return depth;
  return plan.weight * depth +
         (1.0 - plan.weight) * FaceDepthAt(zone, dim, plan.other_face, p);
}

double SquaredDistance(const double* a, const double* b, int dim) {
  double sum = 0.0;
  for (int i = 0; i < dim; ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return sum;
}

}  // namespace

ZoneConstraint::ZoneConstraint(std::string name, ConvexZone zone,
                               int num_agents, int horizon, ZoneOptions options)
    : BuiltinConstraint(std::move(name), zone.dimension(),
                        ZoneSpec{zone, options}),
      num_agents_(num_agents),
      horizon_(horizon) {
  if (this->zone().num_faces() == 0) {
    throw std::invalid_argument("zone '" + this->name() + "': no faces");
  }
  for (const Eigen::VectorXd& n : this->zone().normals()) {
    normals_flat_.insert(normals_flat_.end(), n.data(), n.data() + n.size());
  }
  const long long units = static_cast<long long>(std::max(num_agents, 0)) *
                          std::max(units_per_agent(), 0);
  broad_phase_ = units > this->options().all_terms_up_to;
  if (!broad_phase_) {
    for (int a = 0; a < num_agents; ++a) {
      for (int j = 0; j < units_per_agent(); ++j) AddUnitTerm(a, j);
    }
    return;
  }
  const internal::BoundingBox box =
      internal::ZoneBoundingBox(this->zone(), this->options().margin);
  box_lo_ = box.lo;
  box_hi_ = box.hi;
  has_term_.assign(static_cast<size_t>((units + 63) / 64), 0);
}

void ZoneConstraint::AddUnitTerm(int agent, int unit) {
  if (options().segments) {
    const std::array<PositionRef, 2> stencil = {PositionRef{agent, unit},
                                                PositionRef{agent, unit + 1}};
    AddTerm(stencil, 1);
  } else {
    const std::array<PositionRef, 1> stencil = {PositionRef{agent, unit}};
    AddTerm(stencil, 1);
  }
}

bool ZoneConstraint::DoUpdateTerms(const Trajectory& q,
                                   const TermUpdateOptions& options) {
  if (!broad_phase_) return false;
  if (q.num_agents() != num_agents_ || q.horizon() != horizon_ ||
      q.dimension() != dimension()) {
    throw std::invalid_argument("zone '" + name() +
                                "': trajectory shape does not match");
  }
  bool added = false;
  for (int a = 0; a < num_agents_ && !options.Cancelled(); ++a) {
    added |= UpdateAgentTerms(q, a);
  }
  return added;
}

// A unit gets a term when its bounding box, grown by the activation
// distance r = 2 L_a, meets the box of the zone grown by the margin, and its
// depth exceeds -(margin + r).  Depth is 1-Lipschitz and at least minus the
// Euclidean distance, so every unit within r of the grown zone passes both
// tests, and a unit that moves by less than r before the next update cannot
// enter the zone without a term.
bool ZoneConstraint::UpdateAgentTerms(const Trajectory& q, int agent) {
  const int dim = dimension();
  double longest2 = 0.0;
  std::array<double, 3> lo, hi;  // the agent's bounding box
  for (int i = 0; i < dim; ++i) lo[i] = hi[i] = q.at(agent, 0)[i];
  for (int j = 0; j < horizon_; ++j) {
    const double* next = q.at(agent, j + 1);
    longest2 = std::max(longest2, SquaredDistance(q.at(agent, j), next, dim));
    for (int i = 0; i < dim; ++i) {
      lo[i] = std::min(lo[i], next[i]);
      hi[i] = std::max(hi[i], next[i]);
    }
  }
  const double longest = std::sqrt(longest2);
  const double reach = 2.0 * longest;
  if (!std::isfinite(reach)) return false;  // the verifier reports it
  // No unit can be near when the whole path's box, grown by reach, is not.
  for (int i = 0; i < dim; ++i) {
    if (lo[i] - reach > box_hi_[i] || hi[i] + reach < box_lo_[i]) return false;
  }
  const internal::FlatZone zone{normals_flat_.data(),
                                this->zone().offsets().data(),
                                this->zone().num_faces()};
  const int units = units_per_agent();
  const size_t first_bit = static_cast<size_t>(agent) * units;
  bool added = false;
  for (int j = 0; j < units; ++j) {
    const size_t bit = first_bit + j;
    if (has_term_[bit / 64] >> (bit % 64) & 1ULL) continue;
    const double* a = q.at(agent, j);
    const double* b = options().segments ? q.at(agent, j + 1) : a;
    bool near = true;
    for (int i = 0; i < dim && near; ++i) {
      near = std::min(a[i], b[i]) - reach <= box_hi_[i] &&
             std::max(a[i], b[i]) + reach >= box_lo_[i];
    }
    if (!near || !(UnitDepth(zone, dim, a, b) > -(options().margin + reach))) {
      continue;
    }
    has_term_[bit / 64] |= 1ULL << (bit % 64);
    AddUnitTerm(agent, j);
    added = true;
  }
  return added;
}

void ZoneConstraint::EvaluateTerm(int /*t*/, const double* x, double* d,
                                  double* jacobian) const {
  const internal::FlatZone zone{normals_flat_.data(),
                                this->zone().offsets().data(),
                                this->zone().num_faces()};
  if (options().segments) {
    internal::EvaluateForDimension<SegmentZoneDepth, 2, 0>(dimension(), x, d,
                                                           jacobian, zone);
  } else {
    internal::EvaluateForDimension<PositionZoneDepth, 1, 0>(dimension(), x, d,
                                                            jacobian, zone);
  }
}

void ZoneConstraint::ProjectTerm(int /*t*/, const double* v, double* z) const {
  z[0] = std::min(v[0], -options().margin);
}

std::unique_ptr<Constraint> ZoneConstraint::Clone() const {
  return std::make_unique<ZoneConstraint>(*this);
}

// A unit's term, {agent, j} (and {agent, j + 1} for segments).
bool ZoneConstraint::RestoreTerm(std::span<const PositionRef> stencil) {
  const size_t size = options().segments ? 2 : 1;
  if (!broad_phase_ || stencil.size() != size) return false;
  const int agent = stencil[0].agent;
  const int unit = stencil[0].step;
  if (agent < 0 || agent >= num_agents_ || unit < 0 ||
      unit >= units_per_agent()) {
    return false;
  }
  if (size == 2 && stencil[1] != PositionRef{agent, unit + 1}) return false;
  const size_t bit = static_cast<size_t>(agent) * units_per_agent() + unit;
  if (has_term_[bit / 64] >> (bit % 64) & 1ULL) return false;
  has_term_[bit / 64] |= 1ULL << (bit % 64);
  AddUnitTerm(agent, unit);
  return true;
}

}  // namespace vigil

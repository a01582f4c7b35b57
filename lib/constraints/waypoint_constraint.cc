#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "constraints/argument_checks.h"
#include "constraints/dimension_dispatch.h"
#include "constraints/point_segment_distance.h"
#include "vigil/constraints.h"
#include "vigil/trajectory.h"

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

// Distance from the point to the part [lo, hi] of the segment x.
template <int kDim>
struct SegmentPartDistance {
  const double* point;
  double lo, hi;
  template <typename T>
  void operator()(const T* x, T* d) const {
    T a[kDim], b[kDim], p[kDim];
    for (int i = 0; i < kDim; ++i) {
      a[i] = x[i] + lo * (x[kDim + i] - x[i]);
      b[i] = x[i] + hi * (x[kDim + i] - x[i]);
      p[i] = T(point[i]);
    }
    d[0] = internal::PointSegmentDistance<kDim>(a, b, p);
  }
};

}  // namespace

WaypointConstraint::WaypointConstraint(std::string name, Eigen::VectorXd point,
                                       double radius, StepWindow window,
                                       std::vector<int> agents,
                                       long long all_terms_up_to)
    : BuiltinConstraint(std::move(name),
                        internal::CheckedDimension(
                            static_cast<int>(point.size()), "waypoint point"),
                        WaypointSpec{point, radius, window, std::move(agents),
                                     all_terms_up_to}) {
  const long long units =
      static_cast<long long>(this->agents().size()) * units_per_agent();
  broad_phase_ = units > all_terms_up_to;
  if (broad_phase_) {
    has_term_.assign(static_cast<size_t>((units + 63) / 64), 0);
    return;
  }
  for (const int a : this->agents()) {
    for (int u = 0; u < units_per_agent(); ++u) AddUnitTerm(a, u);
  }
}

void WaypointConstraint::AddUnitTerm(int agent, int unit) {
  const int j = window().first + unit;
  if (window().first == window().last) {
    const std::array<PositionRef, 1> stencil = {PositionRef{agent, j}};
    AddTerm(stencil, 1);
  } else {
    const std::array<PositionRef, 2> stencil = {PositionRef{agent, j},
                                                PositionRef{agent, j + 1}};
    AddTerm(stencil, 1);
  }
}

double WaypointConstraint::UnitDistance(const Trajectory& q, int agent,
                                        int unit) const {
  const int dim = dimension();
  const int j = window().first + unit;
  const double* a = q.at(agent, j);
  const double* b = window().first == window().last ? a : q.at(agent, j + 1);
  // Nearest point of the segment: the clamped projection of the point.
  double ab2 = 0.0, dot = 0.0;
  for (int i = 0; i < dim; ++i) {
    ab2 += (b[i] - a[i]) * (b[i] - a[i]);
    dot += (point()[i] - a[i]) * (b[i] - a[i]);
  }
  const double s = ab2 > 0.0 ? std::clamp(dot / ab2, 0.0, 1.0) : 0.0;
  double sum = 0.0;
  for (int i = 0; i < dim; ++i) {
    const double diff = a[i] + s * (b[i] - a[i]) - point()[i];
    sum += diff * diff;
  }
  return std::sqrt(sum);
}

// Units within radius + 2 L_a get terms: a unit that moves by less than
// 2 L_a before the next update cannot reach the point's radius without
// one.  The nearest unit is added too, so that the projection, which moves
// only the nearest member, moves the same member as with every term.
bool WaypointConstraint::DoUpdateTerms(const Trajectory& q,
                                       const TermUpdateOptions& options) {
  if (!broad_phase_) return false;
  if (q.dimension() != dimension() || q.horizon() < window().last) {
    throw std::invalid_argument("waypoint '" + name() +
                                "': trajectory shape does not match");
  }
  const int units = units_per_agent();
  const int first_segment = std::max(0, window().first - 1);
  const int last_segment = std::min(q.horizon() - 1, window().last);
  bool added = false;
  double nearest = std::numeric_limits<double>::infinity();
  size_t nearest_bit = 0;
  for (size_t k = 0; k < agents().size(); ++k) {
    // Cut short, the scan has not seen every unit: the nearest is left to
    // the update that completes it.
    if (options.Cancelled()) return added;
    const int agent = agents()[k];
    if (agent < 0 || agent >= q.num_agents()) {
      throw std::invalid_argument("waypoint '" + name() +
                                  "': trajectory shape does not match");
    }
    double longest2 = 0.0;
    for (int j = first_segment; j <= last_segment; ++j) {
      double step2 = 0.0;
      for (int i = 0; i < dimension(); ++i) {
        const double d = q.at(agent, j + 1)[i] - q.at(agent, j)[i];
        step2 += d * d;
      }
      longest2 = std::max(longest2, step2);
    }
    const double reach = radius() + 2.0 * std::sqrt(longest2);
    for (int u = 0; u < units; ++u) {
      const size_t bit = k * units + u;
      const double d = UnitDistance(q, agent, u);
      if (d < nearest) {
        nearest = d;
        nearest_bit = bit;
      }
      if (has_term_[bit / 64] >> (bit % 64) & 1ULL || !(d <= reach)) continue;
      has_term_[bit / 64] |= 1ULL << (bit % 64);
      AddUnitTerm(agent, u);
      added = true;
    }
  }
  const bool nearest_found = nearest < std::numeric_limits<double>::infinity();
  if (nearest_found &&
      !(has_term_[nearest_bit / 64] >> (nearest_bit % 64) & 1ULL)) {
    has_term_[nearest_bit / 64] |= 1ULL << (nearest_bit % 64);
    AddUnitTerm(agents()[nearest_bit / units],
                static_cast<int>(nearest_bit % units));
    added = true;
  }
  return added;
}

void WaypointConstraint::RestrictSegment(int t, double lo, double hi) {
  if (window().first == window().last || t < 0 || t >= num_terms() ||
      !(0.0 <= lo && lo <= hi && hi <= 1.0)) {
    throw std::invalid_argument("waypoint '" + name() +
                                "': RestrictSegment needs a segment term and "
                                "0 <= lo <= hi <= 1");
  }
  segment_parts_.resize(num_terms(), {0.0, 1.0});
  segment_parts_[t] = {lo, hi};
}

void WaypointConstraint::EvaluateTerm(int t, const double* x, double* d,
                                      double* jacobian) const {
  if (window().first == window().last) {
    internal::EvaluateForDimension<PointDistance, 1, 0>(
        dimension(), x, d, jacobian, point().data());
  } else if (t < static_cast<int>(segment_parts_.size()) &&
             segment_parts_[t] != std::array<double, 2>{0.0, 1.0}) {
    internal::EvaluateForDimension<SegmentPartDistance, 2, 0>(
        dimension(), x, d, jacobian, point().data(), segment_parts_[t][0],
        segment_parts_[t][1]);
  } else {
    internal::EvaluateForDimension<SegmentDistance, 2, 0>(
        dimension(), x, d, jacobian, point().data());
  }
}

// Member t is the half-line {d_t <= radius}.
double WaypointConstraint::MemberGap(int /*t*/, const double* v) const {
  return v[0] - radius();
}

void WaypointConstraint::ProjectMember(int /*t*/, const double* v,
                                       double* z) const {
  z[0] = std::min(v[0], radius());
}

std::unique_ptr<Constraint> WaypointConstraint::Clone() const {
  return std::make_unique<WaypointConstraint>(*this);
}

// A unit's term: {agent, j} (and {agent, j + 1} for a window of segments).
bool WaypointConstraint::RestoreTerm(std::span<const PositionRef> stencil) {
  const bool segments = window().first != window().last;
  if (!broad_phase_ || stencil.size() != (segments ? 2u : 1u)) return false;
  const auto found =
      std::find(agents().begin(), agents().end(), stencil[0].agent);
  const int unit = stencil[0].step - window().first;
  if (found == agents().end() || unit < 0 || unit >= units_per_agent()) {
    return false;
  }
  if (segments &&
      stencil[1] != PositionRef{stencil[0].agent, stencil[0].step + 1}) {
    return false;
  }
  const size_t bit =
      static_cast<size_t>(found - agents().begin()) * units_per_agent() + unit;
  if (has_term_[bit / 64] >> (bit % 64) & 1ULL) return false;
  has_term_[bit / 64] |= 1ULL << (bit % 64);
  AddUnitTerm(stencil[0].agent, unit);
  return true;
}

}  // namespace vigil

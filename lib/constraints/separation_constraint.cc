#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "constraints/argument_checks.h"
#include "constraints/dimension_dispatch.h"
#include "constraints/point_segment_distance.h"
#include "vigil/constraints.h"
#include "vigil/trajectory.h"

namespace vigil {
namespace {

// Integer cell coordinate of x for cells of size `cell`, clamped so that
// far-away (or non-finite) positions cannot overflow.
long long CellCoordinate(double x, double cell) {
  const double c = std::floor(x / cell);
  if (!(c > -1e15)) return -1000000000000000LL;
  if (!(c < 1e15)) return 1000000000000000LL;
  return static_cast<long long>(c);
}

// Hash of a cell's integer coordinates (buckets are checked for the exact
// cell, so collisions cost time only).
unsigned long long HashCell(const long long* cell, int dim) {
  unsigned long long h = 1469598103934665603ULL;
  for (int i = 0; i < dim; ++i) {
    h ^= static_cast<unsigned long long>(cell[i]) + 0x9e3779b97f4a7c15ULL +
         (h << 6) + (h >> 2);
  }
  return h;
}

// Least distance between agents a and b over one step, both moving
// linearly: the distance from the origin to the segment [u, w] of their
// relative positions.  x = [q_aj, q_a(j+1), q_bj, q_b(j+1)].
template <int kDim>
struct PairSegmentDistance {
  template <typename T>
  void operator()(const T* x, T* d) const {
    T u[kDim], w[kDim], origin[kDim];
    for (int i = 0; i < kDim; ++i) {
      u[i] = x[i] - x[2 * kDim + i];
      w[i] = x[kDim + i] - x[3 * kDim + i];
      origin[i] = T(0.0);
    }
    d[0] = internal::PointSegmentDistance<kDim>(u, w, origin);
  }
};

}  // namespace

SeparationConstraint::SeparationConstraint(std::string name, int dimension,
                                           double distance, int num_agents,
                                           int horizon,
                                           std::vector<double> max_steps)
    : BuiltinConstraint(std::move(name),
                        internal::CheckedDimension(dimension, "separation"),
                        SeparationSpec{distance}),
      num_agents_(num_agents),
      horizon_(horizon),
      max_steps_(std::move(max_steps)) {
  if (static_cast<int>(max_steps_.size()) != num_agents) {
    throw std::invalid_argument("separation: need one max_step per agent");
  }
  double largest = 0.0;
  for (double step : max_steps_) largest = std::max(largest, step);
  activation_radius_ = distance + 2.0 * largest;
}

void SeparationConstraint::EvaluateTerm(int /*t*/, const double* x, double* d,
                                        double* jacobian) const {
  internal::EvaluateForDimension<PairSegmentDistance, 4, 0>(dimension(), x, d,
                                                            jacobian);
}

void SeparationConstraint::ProjectTerm(int /*t*/, const double* v,
                                       double* z) const {
  z[0] = std::max(v[0], distance());
}

unsigned long long SeparationConstraint::Key(int a, int b, int segment) const {
  return (static_cast<unsigned long long>(a) * num_agents_ + b) * horizon_ +
         segment;
}

void SeparationConstraint::CollectCandidates(const Trajectory& q, int step) {
  const int dim = dimension();
  const double cell = activation_radius_;
  // Spatial hash: agents chained per bucket of their cell's hash.
  size_t buckets = 1;
  while (buckets < 2 * static_cast<size_t>(num_agents_)) buckets *= 2;
  const size_t mask = buckets - 1;
  bucket_head_.assign(buckets, -1);
  next_in_bucket_.resize(num_agents_);
  cell_coords_.resize(static_cast<size_t>(num_agents_) * dim);
  for (int a = num_agents_ - 1; a >= 0; --a) {
    long long* coords = &cell_coords_[static_cast<size_t>(a) * dim];
    for (int i = 0; i < dim; ++i) {
      coords[i] = CellCoordinate(q.at(a, step)[i], cell);
    }
    const size_t bucket = HashCell(coords, dim) & mask;
    next_in_bucket_[a] = bucket_head_[bucket];
    bucket_head_[bucket] = a;
  }
  const int num_neighbours = dim == 2 ? 9 : 27;
  const double r2 = activation_radius_ * activation_radius_;
  for (int a = 0; a < num_agents_; ++a) {
    const double* pa = q.at(a, step);
    const long long* coords = &cell_coords_[static_cast<size_t>(a) * dim];
    for (int n = 0; n < num_neighbours; ++n) {
      long long neighbour[3];
      for (int i = 0, code = n; i < dim; ++i, code /= 3) {
        neighbour[i] = coords[i] + (code % 3) - 1;
      }
      const size_t bucket = HashCell(neighbour, dim) & mask;
      for (int b = bucket_head_[bucket]; b >= 0; b = next_in_bucket_[b]) {
        if (b <= a) continue;
        const long long* cb = &cell_coords_[static_cast<size_t>(b) * dim];
        if (!std::equal(neighbour, neighbour + dim, cb)) continue;
        const double* pb = q.at(b, step);
        double dist2 = 0.0;
        for (int i = 0; i < dim; ++i) {
          dist2 += (pa[i] - pb[i]) * (pa[i] - pb[i]);
        }
        if (dist2 > r2) continue;
        // Both segments that end at this step.
        for (int segment : {step - 1, step}) {
          if (segment < 0 || segment >= horizon_) continue;
          const unsigned long long key = Key(a, b, segment);
          if (!term_keys_.contains(key)) new_keys_.push_back(key);
        }
      }
    }
  }
}

bool SeparationConstraint::DoUpdateTerms(const Trajectory& q,
                                         const TermUpdateOptions& options) {
  if (q.num_agents() != num_agents_ || q.horizon() != horizon_ ||
      q.dimension() != dimension()) {
    throw std::invalid_argument("separation '" + name() +
                                "': trajectory shape does not match");
  }
  new_keys_.clear();
  for (int step = 0; step <= horizon_ && !options.Cancelled(); ++step) {
    CollectCandidates(q, step);
  }
  std::sort(new_keys_.begin(), new_keys_.end());
  new_keys_.erase(std::unique(new_keys_.begin(), new_keys_.end()),
                  new_keys_.end());
  for (unsigned long long key : new_keys_) {
    term_keys_.insert(key);
    const int segment = static_cast<int>(key % horizon_);
    const unsigned long long pair = key / horizon_;
    const int a = static_cast<int>(pair / num_agents_);
    const int b = static_cast<int>(pair % num_agents_);
    const std::array<PositionRef, 4> stencil = {
        PositionRef{a, segment}, PositionRef{a, segment + 1},
        PositionRef{b, segment}, PositionRef{b, segment + 1}};
    AddTerm(stencil, 1);
  }
  return !new_keys_.empty();
}

std::unique_ptr<Constraint> SeparationConstraint::Clone() const {
  return std::make_unique<SeparationConstraint>(*this);
}

// A pair's segment term: {a, j}, {a, j + 1}, {b, j}, {b, j + 1}, a < b.
bool SeparationConstraint::RestoreTerm(std::span<const PositionRef> stencil) {
  if (stencil.size() != 4) return false;
  const int a = stencil[0].agent, b = stencil[2].agent;
  const int segment = stencil[0].step;
  if (a < 0 || a >= b || b >= num_agents_ || segment < 0 ||
      segment >= horizon_ || stencil[1] != PositionRef{a, segment + 1} ||
      stencil[2] != PositionRef{b, segment} ||
      stencil[3] != PositionRef{b, segment + 1}) {
    return false;
  }
  if (!term_keys_.insert(Key(a, b, segment)).second) return false;
  AddTerm(stencil, 1);
  return true;
}

}  // namespace vigil

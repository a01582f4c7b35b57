#include "verify/zone_penetration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/vector_norms.h"

namespace vigil::internal {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

ZonePenetration::ZonePenetration(const std::vector<Eigen::VectorXd>& normals,
                                 const std::vector<double>& offsets,
                                 double margin)
    : dimension_(normals.empty() ? 0 : static_cast<int>(normals[0].size())) {
  if (normals.size() != offsets.size()) {
    throw std::invalid_argument("ZonePenetration: normals/offsets mismatch");
  }
  for (size_t k = 0; k < normals.size(); ++k) {
    const double norm = normals[k].norm();
    if (normals[k].size() != dimension_ || !(norm > 0.0)) {
      throw std::invalid_argument("ZonePenetration: bad normal");
    }
    for (int i = 0; i < dimension_; ++i) {
      normals_.push_back(normals[k][i] / norm);
    }
    offsets_.push_back(offsets[k] / norm + margin);
  }
  c_.resize(offsets_.size());
  g_.resize(offsets_.size());
}

double ZonePenetration::Point(const double* p) const {
  const std::size_t n = dimension_;
  double depth = kInfinity;
  for (int k = 0; k < num_faces(); ++k) {
    depth = std::min(depth,
                     offsets_[k] - Dot({&normals_[k * dimension_], n}, {p, n}));
  }
  return std::max(0.0, depth);
}

bool ZonePenetration::MayEnter(const double* lo, const double* hi) const {
  for (int k = 0; k < num_faces(); ++k) {
    const double* n = &normals_[k * dimension_];
    double lowest = 0.0;  // min of n . p over the box
    for (int i = 0; i < dimension_; ++i) {
      if (n[i] > 0.0) {
        lowest += n[i] * lo[i];
      } else if (n[i] < 0.0) {
        lowest += n[i] * hi[i];
      }
    }
    if (!(offsets_[k] - lowest > 0.0)) return false;
  }
  return true;
}

double ZonePenetration::DepthAt(double s) const {
  double depth = kInfinity;
  for (int k = 0; k < num_faces(); ++k)
    depth = std::min(depth, c_[k] - g_[k] * s);
  return depth;
}

bool ZonePenetration::Clip(const double* p0, const double* p1, double* lo,
                           double* hi) {
  *lo = 0.0;
  *hi = 1.0;
  bool inside = true;
  const std::size_t size = dimension_;
  for (int k = 0; k < num_faces(); ++k) {
    const double* n = &normals_[k * dimension_];
    double g = 0.0;
    for (int i = 0; i < dimension_; ++i) g += n[i] * (p1[i] - p0[i]);
    c_[k] = offsets_[k] - Dot({n, size}, {p0, size});
    g_[k] = g;
    // Face k is positive where c_k - g_k s > 0.
    if (g > 0.0) {
      *hi = std::min(*hi, c_[k] / g);
    } else if (g < 0.0) {
      *lo = std::max(*lo, c_[k] / g);
    } else if (!(c_[k] > 0.0)) {
      inside = false;
    }
  }
  return inside && *lo < *hi;
}

SegmentPoint ZonePenetration::Segment(const double* p0, const double* p1) {
  double lo, hi;
  if (!Clip(p0, p1, &lo, &hi)) return {0.0, 0.0};
  SegmentPoint best{DepthAt(lo), lo};
  const double at_hi = DepthAt(hi);
  if (at_hi > best.distance) best = {at_hi, hi};
  // Breakpoints where a maximum can sit: a face whose depth rises (g < 0)
  // meeting one that falls or stays flat (g >= 0), or vice versa.
  for (int k = 0; k < num_faces(); ++k) {
    for (int l = k + 1; l < num_faces(); ++l) {
      if (g_[k] * g_[l] > 0.0 || g_[k] == g_[l]) continue;
      const double s = (c_[k] - c_[l]) / (g_[k] - g_[l]);
      if (!(s > lo && s < hi)) continue;
      const double depth = DepthAt(s);
      if (depth > best.distance) best = {depth, s};
    }
  }
  best.distance = std::max(0.0, best.distance);
  return best;
}

}  // namespace vigil::internal

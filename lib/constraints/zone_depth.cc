#include "constraints/zone_depth.h"

#include <algorithm>
#include <cmath>

namespace vigil::internal {
namespace {

// The lines f_k(s) = c_k + s e_k whose minimum is the depth along [a, b].
class DepthLines {
 public:
  DepthLines(const FlatZone& zone, int dim, const double* a, const double* b)
      : zone_(zone), dim_(dim), a_(a), b_(b) {}
  double c(int k) const {
    const double* n = zone_.normals + k * dim_;
    double v = zone_.offsets[k];
    for (int i = 0; i < dim_; ++i) v -= n[i] * a_[i];
    return v;
  }
  double e(int k) const {
    const double* n = zone_.normals + k * dim_;
    double v = 0.0;
    for (int i = 0; i < dim_; ++i) v -= n[i] * (b_[i] - a_[i]);
    return v;
  }
  double at(int k, double s) const { return c(k) + s * e(k); }

 private:
  const FlatZone& zone_;
  int dim_;
  const double* a_;
  const double* b_;
};

// The face parallel to the segment (|e_k| <= flat_tol) that is active at s,
// or -1.
int ActiveFlatFace(const DepthLines& lines, int num_faces, double s,
                   double value, double flat_tol) {
  const double value_tol = 1e-12 * (1.0 + std::abs(value));
  int flat = -1;
  double flat_value = 0.0;
  for (int k = 0; k < num_faces; ++k) {
    if (std::abs(lines.e(k)) > flat_tol) continue;
    const double v = lines.at(k, s);
    if (v <= value + value_tol && (flat < 0 || v < flat_value)) {
      flat = k;
      flat_value = v;
    }
  }
  return flat;
}

// Midpoint of the interval of s where the flat face is the minimum line.
double PlateauMidpoint(const DepthLines& lines, int num_faces, int flat,
                       double s, double flat_tol) {
  const double v = lines.at(flat, s);
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < num_faces; ++k) {
    const double ek = lines.e(k);
    if (ek > flat_tol) lo = std::max(lo, (v - lines.c(k)) / ek);
    if (ek < -flat_tol) hi = std::min(hi, (v - lines.c(k)) / ek);
  }
  return lo <= hi ? 0.5 * (lo + hi) : s;
}

}  // namespace

SegmentDepthPlan PlanSegmentDepth(const FlatZone& zone, int dim,
                                  const double* a, const double* b) {
  const DepthLines lines(zone, dim, a, b);
  double length2 = 0.0;
  for (int i = 0; i < dim; ++i) length2 += (b[i] - a[i]) * (b[i] - a[i]);
  const double flat_tol = 1e-9 * std::sqrt(length2);

  // Active line at s = 0: least value, ties broken by the least slope.
  int face = 0;
  double cf = lines.c(0), ef = lines.e(0);
  for (int k = 1; k < zone.num_faces; ++k) {
    const double ck = lines.c(k), ek = lines.e(k);
    if (ck < cf || (ck == cf && ek < ef)) face = k, cf = ck, ef = ek;
  }
  // Walk right while the minimum rises; every step lowers the active slope.
  double s = 0.0;
  int prev = -1;
  for (int step = 0; step < zone.num_faces && ef > 0.0; ++step) {
    const double f_active = cf + s * ef;
    int next = -1;
    double next_s = 1.0, next_e = 0.0;
    for (int k = 0; k < zone.num_faces; ++k) {
      const double ek = lines.e(k);
      if (ek >= ef) continue;
      const double gap = std::max(lines.at(k, s) - f_active, 0.0);
      const double sk = s + gap / (ef - ek);
      if (sk < next_s || (next >= 0 && sk == next_s && ek < next_e)) {
        next = k, next_s = sk, next_e = ek;
      }
    }
    if (next < 0) {
      s = 1.0;
      break;
    }
    prev = face, face = next, s = next_s;
    cf = lines.c(face), ef = next_e;
  }

  SegmentDepthPlan plan;
  plan.s = s;
  plan.face = face;
  const int flat =
      ActiveFlatFace(lines, zone.num_faces, s, cf + s * ef, flat_tol);
  if (flat >= 0) {
    plan.face = flat;
    plan.s = PlateauMidpoint(lines, zone.num_faces, flat, s, flat_tol);
  } else if (prev >= 0 && ef < 0.0) {
    const double e_prev = lines.e(prev);
    plan.other_face = prev;
    plan.weight = e_prev / (e_prev - ef);
  }
  return plan;
}

int ShallowestFace(const FlatZone& zone, int dim, const double* p) {
  int best = 0;
  double best_depth = 0.0;
  for (int k = 0; k < zone.num_faces; ++k) {
    const double* n = zone.normals + k * dim;
    double depth = zone.offsets[k];
    for (int i = 0; i < dim; ++i) depth -= n[i] * p[i];
    if (k == 0 || depth < best_depth) best = k, best_depth = depth;
  }
  return best;
}

}  // namespace vigil::internal

// Exact penetration of a point or segment into a convex zone grown by a
// margin, measured from the zone's half-spaces alone.
#ifndef VIGIL_VERIFY_ZONE_PENETRATION_H_
#define VIGIL_VERIFY_ZONE_PENETRATION_H_

#include <Eigen/Core>
#include <vector>

#include "verify/segment_distance.h"

namespace vigil::internal {

// The zone {p : n_k . p < b_k} inflated by `margin`.  Penetration of p is
// max(0, min_k (b_k + margin - n_k . p)) with unit normals (re-normalised
// here, so any positive scaling of a face gives the same answer).
//
// For a segment p0 -> p1 the depth f(s) = min_k (c_k - g_k s) is concave
// and piecewise linear in s.  Segment() first clips [0, 1] to the open set
// where every face is positive (Cyrus-Beck); an empty clip means no
// penetration.  Otherwise the maximum lies at a clip end or at a crossing
// of a rising face with a falling (or flat) one, and every such crossing
// inside the clip is evaluated: exact, O(K^3) for K faces.
//
// Holds scratch buffers so that measuring allocates nothing: not
// thread-safe, use one instance per thread.
class ZonePenetration {
 public:
  ZonePenetration(const std::vector<Eigen::VectorXd>& normals,
                  const std::vector<double>& offsets, double margin);

  int dimension() const { return dimension_; }
  int num_faces() const { return static_cast<int>(offsets_.size()); }

  // False when the closed box [lo, hi] lies wholly on the outer side of
  // one face, so that no point or segment in it penetrates; true
  // otherwise (conservative: the box may still miss the zone).
  bool MayEnter(const double* lo, const double* hi) const;
  // Depth of position p (0 when outside the inflated zone).
  double Point(const double* p) const;
  // Deepest penetration along p0 -> p1 and the s in [0, 1] attaining it
  // (s = 0 when there is none).
  SegmentPoint Segment(const double* p0, const double* p1);

 private:
  // min_k (c_k - g_k s) over the scratch line coefficients.
  double DepthAt(double s) const;
  // Fills c_ and g_ for the segment; returns false when the clip is empty.
  bool Clip(const double* p0, const double* p1, double* lo, double* hi);

  int dimension_;
  std::vector<double> normals_;  // face-major, unit length
  std::vector<double> offsets_;  // b_k + margin, matching the unit normals
  std::vector<double> c_, g_;    // per-face line of the current segment
};

}  // namespace vigil::internal

#endif  // VIGIL_VERIFY_ZONE_PENETRATION_H_

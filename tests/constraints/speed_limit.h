// The user-defined constraint shown in docs/custom-constraints.md: a speed
// limit |q_j - q_{j-1}| <= max_speed at chosen steps, in ~20 lines with
// AutoDiffConstraint.  Kept verbatim in the docs; tested here.
#ifndef VIGIL_TESTS_CONSTRAINTS_SPEED_LIMIT_H_
#define VIGIL_TESTS_CONSTRAINTS_SPEED_LIMIT_H_

#include <algorithm>
#include <cmath>

#include "vigil/autodiff_constraint.h"

// One term reads positions {(a, j-1), (a, j)} (2-D) and writes the speed.
struct SpeedLimit {
  double max_speed;
  template <typename T>
  void operator()(const T* x, T* d) const {
    using std::sqrt;  // ceres::sqrt for Jets, found by argument lookup
    const T dx = x[2] - x[0], dy = x[3] - x[1];
    d[0] = sqrt(dx * dx + dy * dy + 1e-12);  // smooth at zero speed
  }
  // Z = {d <= max_speed}: clamp.
  void Project(const double* v, double* z) const {
    z[0] = std::min(v[0], max_speed);
  }
};
// Dimension 2, stencil of 2 positions, 1 row per term.
using SpeedLimitConstraint = vigil::AutoDiffConstraint<SpeedLimit, 2, 2, 1>;

#endif  // VIGIL_TESTS_CONSTRAINTS_SPEED_LIMIT_H_

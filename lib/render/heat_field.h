// The final information map flattened to the x-y plane for drawing.
#ifndef VIGIL_RENDER_HEAT_FIELD_H_
#define VIGIL_RENDER_HEAT_FIELD_H_

#include <Eigen/Core>
#include <vector>

#include "vigil/information_objective.h"
#include "vigil/trajectory.h"

namespace vigil::internal {

// Either a regular x-y grid (from InformationOptions::grid) or scattered
// points (explicit locations).  In 3-D each x-y column holds the mean over
// z of its locations.
struct HeatField {
  bool regular = false;
  // Regular: value(ix, iy) = values[ix + nx * iy] at (x0 + ix s, y0 + iy s).
  double x0 = 0, y0 = 0, spacing = 1;
  int nx = 0, ny = 0;
  std::vector<double> values;
  // Scattered: one disc of `radius` per point.
  std::vector<Eigen::Vector2d> points;
  double radius = 0.5;
  double min = 0, max = 0;  // over all values
  bool averaged_over_z = false;

  double At(int ix, int iy) const { return values[ix + nx * iy]; }
};

HeatField ComputeHeatField(const InformationObjective& information,
                           const Trajectory& q);

}  // namespace vigil::internal

#endif  // VIGIL_RENDER_HEAT_FIELD_H_

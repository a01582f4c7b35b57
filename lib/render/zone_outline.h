// Outlines of convex zones in the x-y plane, clipped to the figure.
#ifndef VIGIL_RENDER_ZONE_OUTLINE_H_
#define VIGIL_RENDER_ZONE_OUTLINE_H_

#include <Eigen/Core>
#include <vector>

#include "vigil/geometry.h"

namespace vigil::internal {

// The zone's x-y outline (its projection when 3-D) clipped to the box
// [low, high], counter-clockwise; empty when it misses the box.
std::vector<Eigen::Vector2d> ZoneOutline(const ConvexZone& zone,
                                         const Eigen::Vector2d& low,
                                         const Eigen::Vector2d& high);

// Convex hull, counter-clockwise (Andrew's monotone chain).
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points);

// Sutherland-Hodgman clipping of a convex polygon to a box.
std::vector<Eigen::Vector2d> ClipToBox(std::vector<Eigen::Vector2d> polygon,
                                       const Eigen::Vector2d& low,
                                       const Eigen::Vector2d& high);

}  // namespace vigil::internal

#endif  // VIGIL_RENDER_ZONE_OUTLINE_H_

// ShortestDetourThrough: the public face of the detour kernel.
#include <limits>
#include <stdexcept>
#include <string>

#include "audit/detour_kernel.h"
#include "vigil/audit.h"

namespace vigil {
namespace {

template <int kDim>
ZoneDetour Solve(const ConvexZone& zone, const Eigen::VectorXd& p1,
                 const Eigen::VectorXd& p2) {
  const internal::DetourSolution<kDim> solution =
      internal::SolveDetour<kDim>(zone, p1, p2);
  ZoneDetour detour;
  detour.length = solution.length;
  if (solution.length < std::numeric_limits<double>::infinity()) {
    detour.point = solution.point;
  }
  return detour;
}

}  // namespace

ZoneDetour ShortestDetourThrough(const ConvexZone& zone,
                                 const Eigen::VectorXd& p1,
                                 const Eigen::VectorXd& p2) {
  if (p1.size() != zone.dimension() || p2.size() != zone.dimension()) {
    throw std::invalid_argument(
        "ShortestDetourThrough: points have " + std::to_string(p1.size()) +
        " and " + std::to_string(p2.size()) +
        " coordinates, zone has dimension " + std::to_string(zone.dimension()));
  }
  if (!p1.allFinite() || !p2.allFinite()) {
    throw std::invalid_argument("ShortestDetourThrough: non-finite point");
  }
  return zone.dimension() == 2 ? Solve<2>(zone, p1, p2)
                               : Solve<3>(zone, p1, p2);
}

}  // namespace vigil

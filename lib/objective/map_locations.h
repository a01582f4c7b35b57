// The map locations c_l described by InformationOptions.
#ifndef VIGIL_OBJECTIVE_MAP_LOCATIONS_H_
#define VIGIL_OBJECTIVE_MAP_LOCATIONS_H_

#include <Eigen/Core>
#include <vector>

#include "vigil/information_objective.h"

namespace vigil::internal {

// A grid point min + k * spacing belongs to the grid when it is at most
// max + kGridTolerance.
inline constexpr double kGridTolerance = 1e-9;

// Number of grid points along one axis.
double GridPointCount(double min, double max, double spacing);

// The explicit list, or the grid points with the first coordinate varying
// fastest: index = i0 + n0 * (i1 + n1 * i2).  Options must be valid.
std::vector<Eigen::VectorXd> MapLocations(const InformationOptions& options);

}  // namespace vigil::internal

#endif  // VIGIL_OBJECTIVE_MAP_LOCATIONS_H_

// InformationOptions::Validate and the map locations it describes.
#include <cmath>
#include <sstream>

#include "objective/map_locations.h"
#include "vigil/information_objective.h"

namespace vigil {
namespace {

std::string Number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// "field = value: must be <rule>" when `ok` is false, else "".
std::string Check(bool ok, const std::string& field, double value,
                  const std::string& rule) {
  if (ok) return "";
  return field + " = " + Number(value) + ": must be " + rule;
}

bool Finite(const Eigen::VectorXd& v) { return v.allFinite(); }

constexpr double kMaxGridLocations = 1e8;

std::string ValidateLocations(const std::vector<Eigen::VectorXd>& locations) {
  const auto dim = locations[0].size();
  if (dim != 2 && dim != 3) {
    return "locations[0]: dimension " + std::to_string(dim) +
           ": must be 2 or 3";
  }
  for (size_t i = 0; i < locations.size(); ++i) {
    const std::string field = "locations[" + std::to_string(i) + "]";
    if (locations[i].size() != dim) {
      return field + ": dimension " + std::to_string(locations[i].size()) +
             ", expected " + std::to_string(dim) + " (that of locations[0])";
    }
    if (!Finite(locations[i])) return field + ": not finite";
  }
  return "";
}

std::string ValidateGrid(const MapGrid& grid) {
  const auto dim = grid.min.size();
  if (grid.max.size() != dim) {
    return "grid.max: dimension " + std::to_string(grid.max.size()) +
           ", expected " + std::to_string(dim) + " (that of grid.min)";
  }
  if (dim != 2 && dim != 3) {
    return "grid.min: dimension " + std::to_string(dim) + ": must be 2 or 3";
  }
  if (!Finite(grid.min)) return "grid.min: not finite";
  if (!Finite(grid.max)) return "grid.max: not finite";
  if (auto m = Check(std::isfinite(grid.spacing) && grid.spacing > 0,
                     "grid.spacing", grid.spacing, "> 0 and finite");
      !m.empty()) {
    return m;
  }
  double total = 1.0;
  for (int d = 0; d < dim; ++d) {
    if (grid.max[d] < grid.min[d]) {
      std::ostringstream out;  // (string + chains trip GCC 12's -Wrestrict)
      out << "grid.max[" << d << "] = " << grid.max[d]
          << ": must be >= grid.min[" << d << "] = " << grid.min[d];
      return out.str();
    }
    total *= internal::GridPointCount(grid.min[d], grid.max[d], grid.spacing);
  }
  if (total > kMaxGridLocations) {
    return "grid: " + Number(total) +
           " locations: must be <= " + Number(kMaxGridLocations);
  }
  return "";
}

}  // namespace

std::string InformationOptions::Validate() const {
  if (!locations.empty() && grid) {
    return "locations and grid: both set; give one of them";
  }
  if (locations.empty() && !grid) {
    return "locations: empty and no grid given";
  }
  std::string m =
      locations.empty() ? ValidateGrid(*grid) : ValidateLocations(locations);
  if (!m.empty()) return m;
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  for (auto check : {Check(positive(sigma), "sigma", sigma, "> 0"),
                     Check(positive(gain), "gain", gain, "> 0"),
                     Check(std::isfinite(process_noise) && process_noise >= 0,
                           "process_noise", process_noise, ">= 0"),
                     Check(positive(softmin_temperature), "softmin_temperature",
                           softmin_temperature, "> 0"),
                     Check(!sensor_range || positive(*sensor_range),
                           "sensor_range", sensor_range.value_or(0), "> 0"),
                     Check(std::isfinite(weight) && weight >= 0, "weight",
                           weight, ">= 0")}) {
    if (!check.empty()) return check;
  }
  return "";
}

namespace internal {

double GridPointCount(double min, double max, double spacing) {
  return std::floor((max - min + kGridTolerance) / spacing) + 1.0;
}

std::vector<Eigen::VectorXd> MapLocations(const InformationOptions& options) {
  if (!options.locations.empty()) return options.locations;
  const MapGrid& grid = *options.grid;
  const int dim = static_cast<int>(grid.min.size());
  std::vector<int> count(dim);
  size_t total = 1;
  for (int d = 0; d < dim; ++d) {
    count[d] = static_cast<int>(
        GridPointCount(grid.min[d], grid.max[d], grid.spacing));
    total *= count[d];
  }
  std::vector<Eigen::VectorXd> out;
  out.reserve(total);
  std::vector<int> k(dim, 0);
  for (size_t i = 0; i < total; ++i) {
    Eigen::VectorXd c(dim);
    for (int d = 0; d < dim; ++d) c[d] = grid.min[d] + k[d] * grid.spacing;
    out.push_back(c);
    // Odometer increment, first coordinate fastest.
    for (int d = 0; d < dim && ++k[d] == count[d]; ++d) k[d] = 0;
  }
  return out;
}

}  // namespace internal
}  // namespace vigil

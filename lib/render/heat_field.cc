#include "render/heat_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace vigil::internal {
namespace {

void SetRange(HeatField* field, const std::vector<double>& values) {
  field->min = std::numeric_limits<double>::infinity();
  field->max = -field->min;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    field->min = std::min(field->min, v);
    field->max = std::max(field->max, v);
  }
  if (!std::isfinite(field->min)) field->min = field->max = 0.0;
}

HeatField RegularField(const MapGrid& grid,
                       const std::vector<Eigen::VectorXd>& locations,
                       const std::vector<double>& info) {
  HeatField field;
  field.regular = true;
  field.x0 = grid.min[0];
  field.y0 = grid.min[1];
  field.spacing = grid.spacing;
  auto count = [&](int k) {
    return static_cast<int>(
               std::floor((grid.max[k] - grid.min[k]) / grid.spacing + 1e-9)) +
           1;
  };
  field.nx = count(0);
  field.ny = count(1);
  field.averaged_over_z = grid.min.size() == 3;
  std::vector<double> sum(static_cast<size_t>(field.nx) * field.ny, 0.0);
  std::vector<int> n(sum.size(), 0);
  for (size_t l = 0; l < locations.size(); ++l) {
    const int ix = static_cast<int>(
        std::lround((locations[l][0] - field.x0) / field.spacing));
    const int iy = static_cast<int>(
        std::lround((locations[l][1] - field.y0) / field.spacing));
    if (ix < 0 || iy < 0 || ix >= field.nx || iy >= field.ny) continue;
    sum[ix + field.nx * iy] += info[l];
    ++n[ix + field.nx * iy];
  }
  field.values.resize(sum.size());
  for (size_t i = 0; i < sum.size(); ++i) {
    field.values[i] =
        n[i] > 0 ? sum[i] / n[i] : std::numeric_limits<double>::quiet_NaN();
  }
  SetRange(&field, field.values);
  return field;
}

HeatField ScatteredField(const std::vector<Eigen::VectorXd>& locations,
                         const std::vector<double>& info) {
  HeatField field;
  std::map<std::pair<double, double>, std::pair<double, int>> columns;
  for (size_t l = 0; l < locations.size(); ++l) {
    auto& column = columns[{locations[l][0], locations[l][1]}];
    column.first += info[l];
    ++column.second;
    field.averaged_over_z |= column.second > 1;
  }
  for (const auto& [xy, column] : columns) {
    field.points.emplace_back(xy.first, xy.second);
    field.values.push_back(column.first / column.second);
  }
  // Discs of half the median nearest-neighbour distance tile the points.
  std::vector<double> nearest;
  for (size_t i = 0; i < field.points.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < field.points.size(); ++j) {
      if (i != j)
        best = std::min(best, (field.points[i] - field.points[j]).norm());
    }
    if (std::isfinite(best) && best > 0) nearest.push_back(best);
  }
  if (!nearest.empty()) {
    std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2,
                     nearest.end());
    field.radius = 0.5 * nearest[nearest.size() / 2];
  }
  SetRange(&field, field.values);
  return field;
}

}  // namespace

HeatField ComputeHeatField(const InformationObjective& information,
                           const Trajectory& q) {
  const std::vector<double> info = information.FinalInformation(q);
  const std::vector<Eigen::VectorXd>& locations = information.locations();
  const InformationOptions& options = information.options();
  if (options.locations.empty() && options.grid) {
    return RegularField(*options.grid, locations, info);
  }
  return ScatteredField(locations, info);
}

}  // namespace vigil::internal

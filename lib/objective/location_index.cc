#include "objective/location_index.h"

#include <algorithm>

namespace vigil::internal {

LocationIndex::LocationIndex(const std::vector<double>& coords, int dimension,
                             double cell)
    : coords_(&coords),
      dimension_(dimension),
      num_locations_(static_cast<int>(coords.size() / dimension)),
      cell_(cell) {
  if (num_locations_ == 0) return;
  std::array<double, 3> extent{0, 0, 0};
  for (int d = 0; d < dimension_; ++d) {
    double lo = coords[d], hi = coords[d];
    for (int l = 0; l < num_locations_; ++l) {
      lo = std::min(lo, coords[static_cast<size_t>(l) * dimension_ + d]);
      hi = std::max(hi, coords[static_cast<size_t>(l) * dimension_ + d]);
    }
    origin_[d] = lo;
    extent[d] = hi - lo;
  }
  // Bound the cell count by the location count so that sparse explicit
  // lists with a small range do not allocate a huge empty grid.
  const double max_cells = std::max(64.0, 4.0 * num_locations_);
  for (;;) {
    double total = 1.0;
    for (int d = 0; d < dimension_; ++d) {
      total *= std::floor(extent[d] / cell_) + 1.0;
    }
    if (total <= max_cells) break;
    cell_ *= 2.0;
  }
  for (int d = 0; d < dimension_; ++d) {
    cells_[d] = static_cast<int>(std::floor(extent[d] / cell_)) + 1;
  }
  const int num_cells = cells_[0] * cells_[1] * cells_[2];
  std::vector<int> cell_of(num_locations_);
  cell_start_.assign(num_cells + 1, 0);
  for (int l = 0; l < num_locations_; ++l) {
    int index = 0;
    for (int d = dimension_ - 1; d >= 0; --d) {
      const double offset =
          coords[static_cast<size_t>(l) * dimension_ + d] - origin_[d];
      const int c =
          std::min(cells_[d] - 1, static_cast<int>(std::floor(offset / cell_)));
      index = index * cells_[d] + std::max(0, c);
    }
    cell_of[l] = index;
    ++cell_start_[index + 1];
  }
  for (int c = 0; c < num_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  items_.resize(num_locations_);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int l = 0; l < num_locations_; ++l) items_[fill[cell_of[l]]++] = l;
}

}  // namespace vigil::internal

// A uniform-grid bucket index of fixed map locations for radius queries.
#ifndef VIGIL_OBJECTIVE_LOCATION_INDEX_H_
#define VIGIL_OBJECTIVE_LOCATION_INDEX_H_

#include <array>
#include <cmath>
#include <vector>

namespace vigil::internal {

// Buckets locations (dimension 1..3, packed coordinates) into cubic cells of
// side `cell` (enlarged when the bounding box would need far more cells than
// there are locations).  Cells are stored row by row (first coordinate
// fastest), so the cells of one row that meet a query ball are one
// contiguous run: a query costs O(rows met + locations within ~ one cell of
// the ball).
class LocationIndex {
 public:
  LocationIndex() = default;
  LocationIndex(const std::vector<double>& coords, int dimension, double cell);

  // Calls f(location, u) for every location with u = |c - x|^2 < radius2,
  // in a fixed order (cell rows in order, locations by cell within a row,
  // ascending within a cell).  Each row of cells is clipped to the ball's
  // chord, so the candidates are close to the locations actually in range.
  template <class F>
  void ForEachWithin(const double* x, double radius2, F&& f) const {
    if (num_locations_ == 0) return;
    const double radius = std::sqrt(radius2);
    std::array<double, 3> offset{0, 0, 0};  // x relative to the grid origin
    std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (int d = 0; d < dimension_; ++d) offset[d] = x[d] - origin_[d];
    for (int d = 1; d < dimension_; ++d) {
      if (!CellRange(offset[d], radius, cells_[d], &lo[d], &hi[d])) return;
    }
    for (int k = lo[2]; k <= hi[2]; ++k) {
      const double dz2 = dimension_ > 2 ? GapSquared(offset[2], k) : 0.0;
      for (int j = lo[1]; j <= hi[1]; ++j) {
        const double rest =
            radius2 - dz2 - (dimension_ > 1 ? GapSquared(offset[1], j) : 0.0);
        int first_cell, last_cell;
        if (rest < 0.0 || !CellRange(offset[0], std::sqrt(rest), cells_[0],
                                     &first_cell, &last_cell)) {
          continue;
        }
        const int row = (k * cells_[1] + j) * cells_[0];
        const int end = cell_start_[row + last_cell + 1];
        for (int s = cell_start_[row + first_cell]; s < end; ++s) {
          const int l = items_[s];
          const double* c =
              coords_->data() + static_cast<size_t>(l) * dimension_;
          double u = 0.0;
          for (int d = 0; d < dimension_; ++d) {
            const double diff = c[d] - x[d];
            u += diff * diff;
          }
          if (u < radius2) f(l, u);
        }
      }
    }
  }

  double cell() const { return cell_; }

 private:
  // Cells [lo, hi] overlapping [offset - radius, offset + radius]; false
  // when the interval misses the grid.
  bool CellRange(double offset, double radius, int cells, int* lo,
                 int* hi) const {
    const double a = std::floor((offset - radius) / cell_);
    const double b = std::floor((offset + radius) / cell_);
    if (!(b >= 0.0) || !(a <= cells - 1.0)) return false;
    *lo = a < 0.0 ? 0 : static_cast<int>(a);
    *hi = b > cells - 1.0 ? cells - 1 : static_cast<int>(b);
    return true;
  }

  // Squared distance from offset to the slab of cell `index` (0 inside).
  double GapSquared(double offset, int index) const {
    const double below = index * cell_ - offset;
    const double above = offset - (index + 1) * cell_;
    const double gap = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
    return gap * gap;
  }

  const std::vector<double>* coords_ = nullptr;
  int dimension_ = 0;
  int num_locations_ = 0;
  double cell_ = 1.0;
  std::array<double, 3> origin_{0, 0, 0};
  std::array<int, 3> cells_{1, 1, 1};
  std::vector<int> cell_start_;  // CSR over cells (x fastest)
  std::vector<int> items_;       // location indices, by cell
};

}  // namespace vigil::internal

#endif  // VIGIL_OBJECTIVE_LOCATION_INDEX_H_

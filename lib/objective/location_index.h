// A uniform-grid bucket index of fixed map locations for radius queries.
#ifndef VIGIL_OBJECTIVE_LOCATION_INDEX_H_
#define VIGIL_OBJECTIVE_LOCATION_INDEX_H_

#include <array>
#include <cmath>
#include <vector>

namespace vigil::internal {

// Buckets locations (dimension 1..3, packed coordinates) into cubic cells of
// side `cell` (enlarged when the bounding box would need far more cells than
// there are locations).  A query visits the cells overlapping the query
// ball, so it costs O(locations within ~ one cell of the ball).
class LocationIndex {
 public:
  LocationIndex() = default;
  LocationIndex(const std::vector<double>& coords, int dimension, double cell);

  // Calls f(location, u) for every location with u = |c - x|^2 < radius2,
  // in a fixed order (cell by cell, locations ascending within a cell).
  template <class F>
  void ForEachWithin(const double* x, double radius2, F&& f) const {
    if (num_locations_ == 0) return;
    const double radius = std::sqrt(radius2);
    std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (int d = 0; d < dimension_; ++d) {
      if (!CellRange(x[d] - origin_[d], radius, cells_[d], &lo[d], &hi[d])) {
        return;
      }
    }
    for (int k = lo[2]; k <= hi[2]; ++k) {
      for (int j = lo[1]; j <= hi[1]; ++j) {
        const int row = (k * cells_[1] + j) * cells_[0];
        const int first = cell_start_[row + lo[0]];
        const int last = cell_start_[row + hi[0] + 1];
        for (int s = first; s < last; ++s) {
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

// A uniform grid over the bounding boxes of a plan's segments (or
// positions): the zone measure's broad phase.
#ifndef VIGIL_VERIFY_SEGMENT_GRID_H_
#define VIGIL_VERIFY_SEGMENT_GRID_H_

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "vigil/trajectory.h"

namespace vigil::internal {

// Items are agent a's segments q_j -> q_{j+1}, j < T (or its positions j <=
// T), numbered a * items_per_agent() + j.  Each item is listed in every
// cell its box meets, so a point of an item lies in a cell that lists it;
// a query that rules out only cells in which no point can matter therefore
// misses no item that matters.  About one cell per item; a box spanning
// more than kMaxCellsPerItem cells is listed once, as a candidate of
// every query.  Positions must be finite.
class SegmentGrid {
 public:
  // Decides for a closed box [lo, hi] whether any point in it may matter;
  // false only when none can.
  using BoxTest = std::function<bool(const double* lo, const double* hi)>;

  SegmentGrid(const Trajectory& q, bool segments);

  int items_per_agent() const { return per_agent_; }
  // The items listed in cells that may_matter does not rule out, plus the
  // oversized ones: ascending, distinct, into *out (cleared first).
  void Candidates(const BoxTest& may_matter, std::vector<int64_t>* out) const;

 private:
  static constexpr int64_t kMaxCellsPerItem = 64;

  void ChooseCells(int64_t num_items);
  // Cell range of item `id` along every axis; false when it is oversized.
  bool CellRange(int64_t id, int64_t* first, int64_t* last) const;
  int64_t CellIndex(double x, int axis) const;
  int64_t FlatCell(const int64_t* cell) const;
  // The closed box of cells [first, last] (inclusive), padded outwards
  // against round-off.
  void CellBox(const int64_t* first, const int64_t* last, double* lo,
               double* hi) const;
  void AddCell(const int64_t* cell, std::vector<int64_t>* out) const;

  const Trajectory& q_;
  int dimension_, per_agent_;
  bool segments_;
  std::array<double, 3> origin_{}, extent_{};
  std::array<int64_t, 3> cells_{1, 1, 1};
  double cell_size_ = 1.0, pad_ = 0.0;
  std::vector<int64_t> begin_;  // per cell, into items_ (CSR)
  std::vector<int64_t> items_;
  std::vector<int64_t> oversized_;
};

}  // namespace vigil::internal

#endif  // VIGIL_VERIFY_SEGMENT_GRID_H_

#include "verify/segment_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vigil::internal {
namespace {

constexpr int64_t kMaxCellsPerAxis = int64_t{1} << 21;
constexpr int64_t kBlock = 8;  // cells per axis tested together first

}  // namespace

SegmentGrid::SegmentGrid(const Trajectory& q, bool segments)
    : q_(q),
      dimension_(q.dimension()),
      per_agent_(segments ? q.horizon() : q.horizon() + 1),
      segments_(segments) {
  const int64_t num_items = static_cast<int64_t>(q.num_agents()) * per_agent_;
  ChooseCells(num_items);
  const int64_t num_cells = cells_[0] * cells_[1] * cells_[2];
  begin_.assign(num_cells + 1, 0);
  // Two passes, count then fill, so that each cell lists its items in
  // ascending order.
  std::vector<int64_t> next;
  for (int pass = 0; pass < 2; ++pass) {
    for (int64_t id = 0; id < num_items; ++id) {
      int64_t first[3], last[3], cell[3];
      if (!CellRange(id, first, last)) {
        if (pass == 0) oversized_.push_back(id);
        continue;
      }
      for (cell[2] = first[2]; cell[2] <= last[2]; ++cell[2]) {
        for (cell[1] = first[1]; cell[1] <= last[1]; ++cell[1]) {
          for (cell[0] = first[0]; cell[0] <= last[0]; ++cell[0]) {
            const int64_t flat = FlatCell(cell);
            if (pass == 0) {
              ++begin_[flat + 1];
            } else {
              items_[next[flat]++] = id;
            }
          }
        }
      }
    }
    if (pass == 0) {
      for (int64_t c = 0; c < num_cells; ++c) begin_[c + 1] += begin_[c];
      items_.resize(begin_[num_cells]);
      next.assign(begin_.begin(), begin_.end() - 1);
    }
  }
}

// Cells of about the volume per item over the positions' bounding box, at
// most a few per item in all.
void SegmentGrid::ChooseCells(int64_t num_items) {
  const int m = dimension_;
  origin_.fill(0.0);
  extent_.fill(0.0);
  if (num_items == 0 || m == 0) return;
  std::array<double, 3> hi{};
  for (int i = 0; i < m; ++i) {
    origin_[i] = std::numeric_limits<double>::infinity();
    hi[i] = -std::numeric_limits<double>::infinity();
  }
  for (int a = 0; a < q_.num_agents(); ++a) {
    for (int j = 0; j <= q_.horizon(); ++j) {
      const double* p = q_.at(a, j);
      for (int i = 0; i < m; ++i) {
        origin_[i] = std::min(origin_[i], p[i]);
        hi[i] = std::max(hi[i], p[i]);
      }
    }
  }
  double widest = 0.0, scale = 0.0;
  for (int i = 0; i < m; ++i) {
    extent_[i] = hi[i] - origin_[i];
    widest = std::max(widest, extent_[i]);
    scale = std::max(scale, std::max(std::abs(origin_[i]), std::abs(hi[i])));
  }
  // One cell when the positions coincide or their spread overflows.
  if (!(widest > 0.0) || !std::isfinite(widest)) {
    pad_ = std::isfinite(scale) ? 1e-9 * scale : 0.0;
    return;
  }
  double volume = 1.0;
  for (int i = 0; i < m; ++i) volume *= std::max(extent_[i], 1e-3 * widest);
  cell_size_ =
      std::max(std::pow(volume / static_cast<double>(num_items), 1.0 / m),
               1e-6 * widest);
  for (;;) {
    int64_t total = 1;
    for (int i = 0; i < m; ++i) {
      cells_[i] = std::min<int64_t>(
          kMaxCellsPerAxis,
          static_cast<int64_t>(std::floor(extent_[i] / cell_size_)) + 1);
      total *= cells_[i];
    }
    if (total <= 2 * num_items + 8) break;
    cell_size_ *= 1.5;
  }
  pad_ = 1e-9 * (scale + widest + cell_size_);
}

int64_t SegmentGrid::CellIndex(double x, int axis) const {
  if (cells_[axis] == 1) return 0;
  const double cell = std::floor((x - origin_[axis]) / cell_size_);
  return static_cast<int64_t>(
      std::clamp(cell, 0.0, static_cast<double>(cells_[axis] - 1)));
}

int64_t SegmentGrid::FlatCell(const int64_t* cell) const {
  return (cell[2] * cells_[1] + cell[1]) * cells_[0] + cell[0];
}

bool SegmentGrid::CellRange(int64_t id, int64_t* first, int64_t* last) const {
  const int agent = static_cast<int>(id / per_agent_);
  const int j = static_cast<int>(id % per_agent_);
  const double* p0 = q_.at(agent, j);
  const double* p1 = segments_ ? q_.at(agent, j + 1) : p0;
  int64_t span = 1;
  for (int i = 0; i < 3; ++i) {
    first[i] = last[i] = 0;
    if (i >= dimension_) continue;
    first[i] = CellIndex(std::min(p0[i], p1[i]), i);
    last[i] = CellIndex(std::max(p0[i], p1[i]), i);
    span *= last[i] - first[i] + 1;
  }
  return span <= kMaxCellsPerItem;
}

void SegmentGrid::CellBox(const int64_t* first, const int64_t* last, double* lo,
                          double* hi) const {
  for (int i = 0; i < dimension_; ++i) {
    // The first and last cells reach the positions' extremes exactly, so
    // that a cell size of the whole spread never multiplies an infinity.
    lo[i] = first[i] == 0 ? origin_[i] : origin_[i] + first[i] * cell_size_;
    hi[i] = last[i] == cells_[i] - 1 ? origin_[i] + extent_[i]
                                     : origin_[i] + (last[i] + 1) * cell_size_;
    lo[i] -= pad_;
    hi[i] += pad_;
  }
}

void SegmentGrid::AddCell(const int64_t* cell,
                          std::vector<int64_t>* out) const {
  const int64_t flat = FlatCell(cell);
  out->insert(out->end(), items_.begin() + begin_[flat],
              items_.begin() + begin_[flat + 1]);
}

void SegmentGrid::Candidates(const BoxTest& may_matter,
                             std::vector<int64_t>* out) const {
  out->clear();
  double lo[3], hi[3];
  int64_t block_first[3], block_last[3], cell[3];
  const auto blocks = [this](int i) {
    return (cells_[i] + kBlock - 1) / kBlock;
  };
  for (int64_t bz = 0; bz < blocks(2); ++bz) {
    for (int64_t by = 0; by < blocks(1); ++by) {
      for (int64_t bx = 0; bx < blocks(0); ++bx) {
        const int64_t b[3] = {bx, by, bz};
        for (int i = 0; i < 3; ++i) {
          block_first[i] = b[i] * kBlock;
          block_last[i] = std::min(block_first[i] + kBlock, cells_[i]) - 1;
        }
        CellBox(block_first, block_last, lo, hi);
        if (!may_matter(lo, hi)) continue;
        for (cell[2] = block_first[2]; cell[2] <= block_last[2]; ++cell[2]) {
          for (cell[1] = block_first[1]; cell[1] <= block_last[1]; ++cell[1]) {
            for (cell[0] = block_first[0]; cell[0] <= block_last[0];
                 ++cell[0]) {
              CellBox(cell, cell, lo, hi);
              if (may_matter(lo, hi)) AddCell(cell, out);
            }
          }
        }
      }
    }
  }
  out->insert(out->end(), oversized_.begin(), oversized_.end());
  std::sort(out->begin(), out->end());
  out->erase(std::unique(out->begin(), out->end()), out->end());
}

}  // namespace vigil::internal

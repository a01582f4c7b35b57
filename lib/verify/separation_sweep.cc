#include "verify/separation_sweep.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "verify/segment_distance.h"

namespace vigil::internal {
namespace {

// A box spanning more cells than this is tested against every agent.
constexpr int64_t kMaxCellsPerBox = 64;
// Cell indices are clamped here; clamping is monotone, so it only merges
// far cells (more candidates, never a missed pair).
constexpr double kMaxCellIndex = 1e12;

bool SameCell(const int64_t* a, const int64_t* b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

}  // namespace

PairApproach SeparationSweep::Closest(const Trajectory& q, double reach) {
  assert(q.dimension() <= 3);
  PairApproach best;
  if (q.num_agents() < 2) return best;
  dimension_ = q.dimension();
  const int last_segment = std::max(q.horizon() - 1, 0);
  for (int j = 0; j <= last_segment; ++j) SweepSegment(q, j, reach, &best);
  return best;
}

int64_t SeparationSweep::CellIndex(double x, int axis) const {
  const double cell = std::floor((x - origin_[axis]) / cell_size_);
  return static_cast<int64_t>(std::clamp(cell, 0.0, kMaxCellIndex));
}

void SeparationSweep::BuildBoxes(const Trajectory& q, int step, double reach) {
  const int n = q.num_agents(), m = dimension_;
  const int next = std::min(step + 1, q.horizon());
  lo_.resize(static_cast<size_t>(n) * m);
  hi_.resize(static_cast<size_t>(n) * m);
  extents_.resize(n);
  for (int i = 0; i < m; ++i) origin_[i] = std::numeric_limits<double>::max();
  for (int a = 0; a < n; ++a) {
    const double* p0 = q.at(a, step);
    const double* p1 = q.at(a, next);
    double extent = 0.0;
    for (int i = 0; i < m; ++i) {
      lo_[a * m + i] = std::min(p0[i], p1[i]) - 0.5 * reach;
      hi_[a * m + i] = std::max(p0[i], p1[i]) + 0.5 * reach;
      extent = std::max(extent, std::abs(p1[i] - p0[i]));
      origin_[i] = std::min(origin_[i], lo_[a * m + i]);
    }
    extents_[a] = extent;
  }
  // Cells at least `reach` wide and as wide as a typical step: most boxes
  // then span at most 3 cells per axis.
  std::nth_element(extents_.begin(), extents_.begin() + n / 2, extents_.end());
  cell_size_ = std::max(reach, extents_[n / 2]);
  if (!(cell_size_ > 0.0) || !std::isfinite(cell_size_)) cell_size_ = 1.0;
}

bool SeparationSweep::BoxesOverlap(int a, int b) const {
  const int m = dimension_;
  for (int i = 0; i < m; ++i) {
    if (lo_[a * m + i] > hi_[b * m + i] || lo_[b * m + i] > hi_[a * m + i]) {
      return false;
    }
  }
  return true;
}

void SeparationSweep::TestPair(const Trajectory& q, int step, int a, int b,
                               PairApproach* best) const {
  if (!BoxesOverlap(a, b)) return;
  const int next = std::min(step + 1, q.horizon());
  const SegmentPoint approach = ClosestApproach(
      q.at(a, step), q.at(a, next), q.at(b, step), q.at(b, next), dimension_);
  if (approach.distance < best->distance) {
    *best = {approach.distance, std::min(a, b), std::max(a, b), step,
             approach.s};
  }
}

void SeparationSweep::SweepSegment(const Trajectory& q, int step, double reach,
                                   PairApproach* best) {
  BuildBoxes(q, step, reach);
  const int n = q.num_agents(), m = dimension_;
  entries_.clear();
  big_.clear();
  is_big_.assign(n, 0);
  for (int a = 0; a < n; ++a) {
    int64_t first[3] = {0, 0, 0}, last[3] = {0, 0, 0};
    int64_t cells = 1;
    for (int i = 0; i < m; ++i) {
      first[i] = CellIndex(lo_[a * m + i], i);
      last[i] = CellIndex(hi_[a * m + i], i);
      cells *= std::min<int64_t>(last[i] - first[i] + 1, kMaxCellsPerBox + 1);
    }
    if (cells > kMaxCellsPerBox) {
      is_big_[a] = 1;
      big_.push_back(a);
      continue;
    }
    for (int64_t x = first[0]; x <= last[0]; ++x) {
      for (int64_t y = first[1]; y <= last[1]; ++y) {
        for (int64_t z = first[2]; z <= last[2]; ++z) {
          entries_.push_back({{x, y, z}, a});
        }
      }
    }
  }
  std::sort(entries_.begin(), entries_.end(),
            [](const CellEntry& u, const CellEntry& v) {
              if (u.cell[0] != v.cell[0]) return u.cell[0] < v.cell[0];
              if (u.cell[1] != v.cell[1]) return u.cell[1] < v.cell[1];
              if (u.cell[2] != v.cell[2]) return u.cell[2] < v.cell[2];
              return u.agent < v.agent;
            });
  for (size_t begin = 0; begin < entries_.size();) {
    size_t end = begin + 1;
    while (end < entries_.size() &&
           SameCell(entries_[end].cell, entries_[begin].cell)) {
      ++end;
    }
    const int64_t* cell = entries_[begin].cell;
    for (size_t u = begin; u < end; ++u) {
      for (size_t v = u + 1; v < end; ++v) {
        const int a = entries_[u].agent, b = entries_[v].agent;
        // Test the pair only in the cell of its intersection's low corner.
        bool owner = true;
        for (int i = 0; i < m && owner; ++i) {
          owner =
              CellIndex(std::max(lo_[a * m + i], lo_[b * m + i]), i) == cell[i];
        }
        if (owner) TestPair(q, step, a, b, best);
      }
    }
    begin = end;
  }
  for (int b : big_) {
    for (int a = 0; a < n; ++a) {
      if (a == b || (is_big_[a] && a < b)) continue;
      TestPair(q, step, a, b, best);
    }
  }
}

}  // namespace vigil::internal

// Closest approach over all pairs of agents moving linearly between steps,
// with an exact spatial-hash broad phase.
#ifndef VIGIL_VERIFY_SEPARATION_SWEEP_H_
#define VIGIL_VERIFY_SEPARATION_SWEEP_H_

#include <cstdint>
#include <limits>
#include <vector>

#include "vigil/trajectory.h"

namespace vigil::internal {

struct PairApproach {
  double distance = std::numeric_limits<double>::infinity();
  int agent_a = -1, agent_b = -1;  // agent_a < agent_b
  int step = -1;                   // segment step -> step + 1
  double s = 0.0;                  // where along the segment
};

// For each segment j -> j + 1 every agent's swept box, grown by reach / 2 on
// every side, is put into a uniform grid; two agents closer than `reach` at
// some instant have overlapping grown boxes, so they share a cell and no
// such pair is missed.  A pair is tested only in the cell holding the low
// corner of the boxes' intersection (no duplicates, no hash set).  Boxes
// spanning too many cells are tested against every agent directly.  Cost
// is O(n log n) per step for spread agents.
//
// Positions must be finite.  Keeps its buffers between calls.
class SeparationSweep {
 public:
  // The closest approach among pairs whose grown boxes overlap on some
  // segment (every pair closer than `reach` included); distance = infinity
  // when no pair comes that close.
  PairApproach Closest(const Trajectory& q, double reach);

 private:
  struct CellEntry {
    int64_t cell[3];
    int agent;
  };
  void SweepSegment(const Trajectory& q, int step, double reach,
                    PairApproach* best);
  void BuildBoxes(const Trajectory& q, int step, double reach);
  void TestPair(const Trajectory& q, int step, int a, int b,
                PairApproach* best) const;
  bool BoxesOverlap(int a, int b) const;
  int64_t CellIndex(double x, int axis) const;

  int dimension_ = 0;
  double cell_size_ = 1.0;
  double origin_[3] = {0.0, 0.0, 0.0};
  std::vector<double> lo_, hi_;  // agent-major grown boxes
  std::vector<double> extents_;  // scratch for the median box size
  std::vector<CellEntry> entries_;
  std::vector<unsigned char> is_big_;
  std::vector<int> big_;
};

}  // namespace vigil::internal

#endif  // VIGIL_VERIFY_SEPARATION_SWEEP_H_

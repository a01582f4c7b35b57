// What every measurement of the verifier reads: the problem, the trajectory
// and which of its positions are finite.
#ifndef VIGIL_VERIFY_MEASURE_CONTEXT_H_
#define VIGIL_VERIFY_MEASURE_CONTEXT_H_

#include <memory>
#include <string>
#include <vector>

#include "verify/segment_grid.h"
#include "vigil/problem.h"
#include "vigil/trajectory.h"
#include "vigil/verifier.h"

namespace vigil::internal {

class MeasureContext {
 public:
  // Throws ProblemError when q's shape does not match the problem.
  MeasureContext(const Problem& problem, const Trajectory& q);

  const Problem& problem() const { return problem_; }
  const Trajectory& q() const { return q_; }
  int dimension() const { return q_.dimension(); }
  int horizon() const { return q_.horizon(); }
  int num_agents() const { return q_.num_agents(); }
  const std::string& agent_name(int agent) const {
    return problem_.agent(agent).name;
  }

  bool finite(int agent, int step) const {
    return finite_[static_cast<size_t>(agent) * (horizon() + 1) + step] != 0;
  }
  // First step in [first, last] where `agent` is not finite, or -1.
  int FirstNonFinite(int agent, int first, int last) const;
  // Marks `row` infinitely violated because of (agent, step).
  void SetNonFinite(int agent, int step, ConstraintViolation* row) const;
  // Marks `row` as above for the first non-finite position, agent-major
  // (found once, not per constraint); false when every position is finite.
  bool SetFirstNonFinite(ConstraintViolation* row) const;

  // The grid over every segment (or position), built on first use and
  // shared by the measures of all zones; positions must be finite.
  const SegmentGrid& Grid(bool segments) const;
  // Scratch for a measure's candidate list (one measure at a time).
  std::vector<int64_t>& candidates() const { return candidates_; }

 private:
  const Problem& problem_;
  const Trajectory& q_;
  std::vector<unsigned char> finite_;               // per (agent, step)
  int first_bad_agent_ = -1, first_bad_step_ = -1;  // agent-major
  mutable std::unique_ptr<SegmentGrid> grids_[2];   // positions, segments
  mutable std::vector<int64_t> candidates_;
};

// Short number for details: "0.3", "1.25e-07", "inf".
std::string FormatNumber(double value);

}  // namespace vigil::internal

#endif  // VIGIL_VERIFY_MEASURE_CONTEXT_H_

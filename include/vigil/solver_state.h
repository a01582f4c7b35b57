// The solver's state between solves, for exact warm starts.
//
//   vigil::Solver solver;
//   solver.Setup(options, &problem);
//   solver.Solve(&q, &summary);              // e.g. 100 iterations
//   vigil::SolverState state = solver.state();
//   ...                                      // saved in a plan, read back
//   solver.WarmStart(q, state);
//   solver.Solve(&q, &summary);              // iterations 101, 102, ...
//
// A warm start from the state of a solve that ended at its iteration limit
// continues that solve exactly: N + M iterations from the state equal N + M
// iterations in one solve (the same iterates, penalties and verdicts).
#ifndef VIGIL_SOLVER_STATE_H_
#define VIGIL_SOLVER_STATE_H_

#include <map>
#include <string>
#include <vector>

#include "vigil/constraint.h"

namespace vigil {

// One constraint's share of a state, in problem order.
struct StateBlock {
  std::string name;  // the constraint's name
  int rows = 0;      // its rows of z and u, contiguous, in block order
  int terms = 0;     // its number of terms when the state was taken
  // The stencils of its last appended_terms.size() terms, those that solves
  // appended (Constraint::UpdateTerms): a new copy of the problem gets them
  // back (Constraint::RestoreTerm) before the state is used.
  std::vector<std::vector<PositionRef>> appended_terms;
  bool operator==(const StateBlock&) const = default;
};

struct SolverState {
  std::vector<StateBlock> layout;
  // The scaled duals' split variables z and u, one value per row of the
  // layout, and the penalty rho of each constraint.
  std::vector<double> z, u, rho;
  // Everything else the solver carries from one iteration to the next (the
  // current iterate, the iteration count, damping, penalty bookkeeping, the
  // infeasibility detector's window, the best feasible iterate, ...), by
  // name.  Written and read by the solver only; kept exactly by plan files.
  std::map<std::string, std::vector<double>> carry;

  bool empty() const { return layout.empty() && z.empty() && carry.empty(); }
  int num_rows() const;  // the sum of the layout's rows
};

}  // namespace vigil

#endif  // VIGIL_SOLVER_STATE_H_

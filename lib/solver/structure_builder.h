// The structures the solver builds from a problem's current terms: the
// stacked functions (every constraint, then the residuals of every
// least-squares objective term), their sparse Jacobian, the ADMM rows and
// the normal matrix's pattern.  One definition, used by the solver, its
// tests and the benchmarks.
#ifndef VIGIL_SOLVER_STRUCTURE_BUILDER_H_
#define VIGIL_SOLVER_STRUCTURE_BUILDER_H_

#include <functional>
#include <memory>
#include <vector>

#include "solver/admm_constraints.h"
#include "solver/normal_matrix.h"
#include "solver/reachability.h"
#include "solver/stacked_jacobian.h"
#include "solver/variable_layout.h"
#include "vigil/problem.h"

namespace vigil::internal {

// The functions the solver stacks, in the order of their rows: function c
// < problem.num_constraints() is constraint c, then come the residuals of
// the least-squares objective terms, in the problem's order.
std::vector<const StencilFunction*> StackedFunctions(const Problem& problem);

// Lets every constraint add the terms it needs at q (Constraint::
// UpdateTerms, e.g. the separation pairs now near); returns whether any
// constraint added one, i.e. whether the structure must be built again.
// `options.cancel` is polled within each constraint's update and between
// constraints; once it fires, the constraints left are not updated.
bool UpdateConstraintTerms(Problem* problem, const Trajectory& q,
                           const TermUpdateOptions& options = {});

struct SolverStructure {
  std::unique_ptr<StackedJacobian> jacobian;
  std::unique_ptr<AdmmConstraints> rows;  // refers to *jacobian
  std::unique_ptr<NormalMatrix> normal;   // the pattern of J^T J + curvature
};

// The structure of problem's current terms; `reachability` restricts the
// unions' members (AdmmConstraints) and must outlive the result.
// `stopped` (may be empty) is checked before each of its three parts: once
// it returns true the parts not built yet stay null.
SolverStructure BuildSolverStructure(const Problem& problem,
                                     const VariableLayout& layout,
                                     const Reachability& reachability,
                                     int num_threads,
                                     const std::function<bool()>& stopped = {});

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_STRUCTURE_BUILDER_H_

#include "solver/structure_builder.h"

#include <utility>

namespace vigil::internal {

std::vector<const StencilFunction*> StackedFunctions(const Problem& problem) {
  std::vector<const StencilFunction*> functions;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    functions.push_back(&problem.constraint(c));
  }
  for (int i = 0; i < problem.num_objective_terms(); ++i) {
    if (const StencilFunction* r = problem.objective_term(i).residuals()) {
      functions.push_back(r);
    }
  }
  return functions;
}

bool UpdateConstraintTerms(Problem* problem, const Trajectory& q,
                           const TermUpdateOptions& options) {
  bool added = false;
  for (int c = 0; c < problem->num_constraints() && !options.Cancelled(); ++c) {
    added |= problem->mutable_constraint(c).UpdateTerms(q, options);
  }
  return added;
}

SolverStructure BuildSolverStructure(const Problem& problem,
                                     const VariableLayout& layout,
                                     const Reachability& reachability,
                                     int num_threads,
                                     const std::function<bool()>& stopped) {
  SolverStructure s;
  if (stopped && stopped()) return s;
  s.jacobian = std::make_unique<StackedJacobian>(StackedFunctions(problem),
                                                 layout, num_threads);
  if (stopped && stopped()) return s;
  s.rows =
      std::make_unique<AdmmConstraints>(problem, *s.jacobian, reachability);
  if (stopped && stopped()) return s;
  s.normal = std::make_unique<NormalMatrix>(*s.jacobian, layout);
  return s;
}

}  // namespace vigil::internal

// Appending fresh ADMM rows for appended constraints (see the header).
#include "secure/solver_state_extension.h"

#include <vector>

#include "solver/admm_constraints.h"

namespace vigil::internal {
namespace {

// z += P_c(D_c(q)) for a separable constraint: its rows start at their
// projected values, as the solver starts rows of its own.
void AppendProjectedValues(const Constraint& constraint, const Trajectory& q,
                           std::vector<double>* z) {
  const int dim = constraint.dimension();
  std::vector<double> d(constraint.num_rows()), x;
  for (int t = 0; t < constraint.num_terms(); ++t) {
    const auto stencil = constraint.term_stencil(t);
    x.resize(stencil.size() * dim);
    for (size_t k = 0; k < stencil.size(); ++k) {
      const double* p = q.at(stencil[k].agent, stencil[k].step);
      for (int i = 0; i < dim; ++i) x[k * dim + i] = p[i];
    }
    constraint.EvaluateTerm(t, x.data(), d.data() + constraint.row_offset(t),
                            nullptr);
  }
  const size_t begin = z->size();
  z->resize(begin + d.size());
  constraint.Project(d.data(), z->data() + begin);
}

}  // namespace

bool ExtendSolverState(const Problem& problem, int old_constraints,
                       const Trajectory& q, double initial_rho,
                       SolverState* state) {
  size_t old_rows = 0;
  for (int c = 0; c < old_constraints; ++c) {
    old_rows += AdmmRows(problem.constraint(c));
  }
  if (state->z.size() != old_rows || state->u.size() != old_rows ||
      state->rho.size() != static_cast<size_t>(old_constraints)) {
    *state = SolverState{};
    return false;
  }
  for (int c = old_constraints; c < problem.num_constraints(); ++c) {
    const Constraint& constraint = problem.constraint(c);
    if (EntersAsScalarRow(constraint)) {
      state->z.push_back(0.0);  // P((-inf, 0]) of a distance >= 0
    } else {
      AppendProjectedValues(constraint, q, &state->z);
    }
    state->u.resize(state->z.size(), 0.0);
    state->rho.push_back(initial_rho);
  }
  return true;
}

}  // namespace vigil::internal

#include "solver/state_layout.h"

#include <algorithm>

#include "solver/admm_constraints.h"

namespace vigil {

int SolverState::num_rows() const {
  int rows = 0;
  for (const StateBlock& block : layout) rows += block.rows;
  return rows;
}

}  // namespace vigil

namespace vigil::internal {
namespace {

std::vector<PositionRef> Stencil(const Constraint& constraint, int t) {
  const auto stencil = constraint.term_stencil(t);
  return {stencil.begin(), stencil.end()};
}

// First term of the block's appended ones.
int FirstAppended(const StateBlock& block) {
  return block.terms - static_cast<int>(block.appended_terms.size());
}

std::string Quoted(const std::string& name) { return "'" + name + "'"; }

// z += P_c(D_c(q)) for a separable constraint.
void AppendProjectedValues(const Constraint& constraint, const Trajectory& q,
                           std::vector<double>* z) {
  const int dim = constraint.dimension();
  std::vector<double> d(constraint.num_rows()), x;
  for (int t = 0; t < constraint.num_terms(); ++t) {
    const auto stencil = constraint.term_stencil(t);
    x.resize(stencil.size() * dim);
    for (size_t k = 0; k < stencil.size(); ++k) {
      const double* p = q.at(stencil[k].agent, stencil[k].step);
      std::copy_n(p, dim, x.begin() + static_cast<long>(k * dim));
    }
    constraint.EvaluateTerm(t, x.data(), d.data() + constraint.row_offset(t),
                            nullptr);
  }
  const size_t begin = z->size();
  z->resize(begin + d.size());
  constraint.Project(d.data(), z->data() + begin);
}

}  // namespace

std::vector<StateBlock> StateLayoutOf(const Problem& problem,
                                      std::span<const int> appended_from) {
  std::vector<StateBlock> layout;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const Constraint& constraint = problem.constraint(c);
    StateBlock block{
        constraint.name(), AdmmRows(constraint), constraint.num_terms(), {}};
    const int from = c < static_cast<int>(appended_from.size())
                         ? appended_from[c]
                         : constraint.num_terms();
    for (int t = std::max(from, 0); t < constraint.num_terms(); ++t) {
      block.appended_terms.push_back(Stencil(constraint, t));
    }
    layout.push_back(std::move(block));
  }
  return layout;
}

std::vector<int> AppendedFrom(const std::vector<StateBlock>& layout,
                              const Problem& problem) {
  std::vector<int> from;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    from.push_back(c < static_cast<int>(layout.size())
                       ? FirstAppended(layout[c])
                       : problem.constraint(c).num_terms());
  }
  return from;
}

std::string LayoutMismatch(const std::vector<StateBlock>& layout,
                           const Problem& problem) {
  if (static_cast<int>(layout.size()) != problem.num_constraints()) {
    return "the state has " + std::to_string(layout.size()) +
           " constraints, the problem " +
           std::to_string(problem.num_constraints());
  }
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const Constraint& constraint = problem.constraint(c);
    const StateBlock& block = layout[c];
    if (block.name != constraint.name()) {
      return "constraint " + std::to_string(c) + " is " + Quoted(block.name) +
             " in the state, " + Quoted(constraint.name()) + " in the problem";
    }
    if (block.terms != constraint.num_terms() ||
        block.rows != AdmmRows(constraint)) {
      return Quoted(block.name) + " has " + std::to_string(block.terms) +
             " terms and " + std::to_string(block.rows) +
             " rows in the state, " + std::to_string(constraint.num_terms()) +
             " and " + std::to_string(AdmmRows(constraint)) + " in the problem";
    }
  }
  return "";
}

std::string RestoreTerms(const std::vector<StateBlock>& layout,
                         Problem* problem) {
  if (static_cast<int>(layout.size()) != problem->num_constraints()) {
    return LayoutMismatch(layout, *problem);
  }
  for (int c = 0; c < problem->num_constraints(); ++c) {
    const Constraint& constraint = problem->constraint(c);
    const StateBlock& block = layout[c];
    const int first = FirstAppended(block);
    const int now = constraint.num_terms();
    if (block.name != constraint.name() || first < 0 || now < first ||
        now > block.terms) {
      return LayoutMismatch(layout, *problem);
    }
    for (int t = first; t < now; ++t) {
      if (Stencil(constraint, t) != block.appended_terms[t - first]) {
        return Quoted(block.name) + ": term " + std::to_string(t) +
               " differs from the state's";
      }
    }
  }
  for (int c = 0; c < problem->num_constraints(); ++c) {
    Constraint& constraint = problem->mutable_constraint(c);
    const StateBlock& block = layout[c];
    const int first = FirstAppended(block);
    for (int t = constraint.num_terms(); t < block.terms; ++t) {
      if (!constraint.RestoreTerm(block.appended_terms[t - first])) {
        return Quoted(block.name) + ": the state's term " + std::to_string(t) +
               " is not one this constraint can have";
      }
    }
  }
  return "";
}

bool ExtendState(const Problem& problem, const Trajectory& q, double rho,
                 SolverState* state) {
  const int old = static_cast<int>(state->layout.size());
  const size_t rows = static_cast<size_t>(state->num_rows());
  bool fits = old <= problem.num_constraints() && state->z.size() == rows &&
              state->u.size() == rows &&
              state->rho.size() == static_cast<size_t>(old);
  for (int c = 0; fits && c < old; ++c) {
    const Constraint& constraint = problem.constraint(c);
    fits = state->layout[c].name == constraint.name() &&
           state->layout[c].rows == AdmmRows(constraint);
  }
  if (!fits) {
    *state = SolverState{};
    return false;
  }
  const std::vector<int> from = AppendedFrom(state->layout, problem);
  for (int c = old; c < problem.num_constraints(); ++c) {
    const Constraint& constraint = problem.constraint(c);
    if (EntersAsScalarRow(constraint)) {
      state->z.push_back(0.0);
    } else {
      AppendProjectedValues(constraint, q, &state->z);
    }
    state->u.resize(state->z.size(), 0.0);
    state->rho.push_back(rho);
  }
  state->layout = StateLayoutOf(problem, from);
  state->carry.clear();
  return true;
}

}  // namespace vigil::internal

#include "solver/polish.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "vigil/verifier.h"

namespace vigil::internal {
namespace {

// Per-term linearised inequalities n_g . (D_g - a_g) <= 0.
class ActiveSet {
 public:
  ActiveSet(const StackedJacobian& jacobian, int num_constraints)
      : jacobian_(jacobian),
        num_constraint_terms_(num_constraints > 0 ? jacobian.function_term_end(
                                                        num_constraints - 1)
                                                  : 0),
        active_(num_constraint_terms_, 0),
        normal_(jacobian.num_rows(), 0.0),
        anchor_(jacobian.num_rows(), 0.0) {}

  // Activates term g with normal along `direction` (its rows) and anchor
  // `point - margin * normal`, when the direction is non-zero.
  void Set(int g, const double* direction, const double* point, double margin) {
    const auto& term = jacobian_.term(g);
    double norm = 0.0;
    for (int r = 0; r < term.rows; ++r) norm += direction[r] * direction[r];
    norm = std::sqrt(norm);
    if (!(norm > 0.0) || !std::isfinite(norm)) return;
    active_[g] = 1;
    for (int r = 0; r < term.rows; ++r) {
      normal_[term.row_begin + r] = direction[r] / norm;
      anchor_[term.row_begin + r] =
          point[r] - margin * normal_[term.row_begin + r];
    }
  }

  int num_terms() const { return num_constraint_terms_; }
  bool active(int g) const { return active_[g] != 0; }
  // s_g = n_g . (D_g - a_g).
  double Residual(int g, const std::vector<double>& d) const {
    const auto& term = jacobian_.term(g);
    double s = 0.0;
    for (int r = term.row_begin; r < term.row_begin + term.rows; ++r) {
      s += normal_[r] * (d[r] - anchor_[r]);
    }
    return s;
  }
  // Overwrites the term's Jacobian block with the single row n_g^T J_g.
  void ReduceBlock(int g, double* block) const {
    const auto& term = jacobian_.term(g);
    const int k = term.num_columns;
    for (int i = 0; i < k; ++i) {
      double sum = 0.0;
      for (int r = 0; r < term.rows; ++r) {
        sum += normal_[term.row_begin + r] * block[r * k + i];
      }
      block[i] = sum;
    }
    std::fill(block + k, block + term.rows * k, 0.0);
  }

 private:
  const StackedJacobian& jacobian_;
  int num_constraint_terms_;
  std::vector<unsigned char> active_;
  std::vector<double> normal_, anchor_;
};

// Activates the terms whose current value lies outside their set.
void ActivateViolated(const Problem& problem, const StackedJacobian& jacobian,
                      int num_constraints, const Reachability& reachability,
                      const std::vector<double>& d, double margin,
                      std::vector<double>* projection,
                      std::vector<double>* difference, ActiveSet* active,
                      PhaseTimes* times) {
  {
    ScopedTimer timer(&times->projection);
    for (int c = 0; c < num_constraints; ++c) {
      const int begin = jacobian.function_row_begin(c);
      // The scratch rows of the difference are overwritten below.
      reachability.Project(problem.constraint(c), c, d.data() + begin,
                           projection->data() + begin,
                           difference->data() + begin);
    }
  }
  for (size_t r = 0; r < projection->size(); ++r) {
    (*difference)[r] = d[r] - (*projection)[r];
  }
  for (int g = 0; g < active->num_terms(); ++g) {
    const int row = jacobian.term(g).row_begin;
    active->Set(g, difference->data() + row, projection->data() + row, margin);
  }
}

}  // namespace

PolishResult Polish(const Problem& problem, const VariableLayout& layout,
                    const StackedJacobian& jacobian, NormalMatrix* normal,
                    SparseCholesky* cholesky, int num_constraints,
                    const Reachability& reachability, std::span<const double> z,
                    std::span<const double> u, const PolishSettings& settings,
                    PhaseTimes* times, Trajectory* q) {
  PolishResult result;
  const int n = layout.num_variables();
  const int m = static_cast<int>(z.size());
  ActiveSet active(jacobian, num_constraints);
  for (int g = 0; g < active.num_terms(); ++g) {
    const int row = jacobian.term(g).row_begin;
    active.Set(g, u.data() + row, z.data() + row, settings.margin);
  }
  std::vector<double> x0(n), x(n), rhs(n), projection(m), difference(m);
  std::vector<double> weights(jacobian.num_terms(), 0.0);
  std::vector<double> residual(jacobian.num_terms(), 0.0);
  layout.Gather(*q, x0.data());
  x = x0;
  Trajectory trial = *q;
  StackedValues values;
  for (int it = 0; it < settings.max_iterations; ++it) {
    if (settings.stop != nullptr &&
        settings.stop->Check() != StopReason::kNone) {
      result.message = "polish: " + settings.stop->message();
      return result;
    }
    {
      ScopedTimer timer(&times->jacobian);
      jacobian.Evaluate(trial, true, &values);
    }
    ActivateViolated(problem, jacobian, num_constraints, reachability, values.d,
                     settings.margin, &projection, &difference, &active, times);
    std::fill(weights.begin(), weights.end(), 0.0);
    for (int i = 0; i < n; ++i) rhs[i] = -settings.proximal * (x[i] - x0[i]);
    int rows = 0;
    for (int g = 0; g < active.num_terms(); ++g) {
      if (!active.active(g)) continue;
      const double s = active.Residual(g, values.d);
      if (!(s > 0.0)) continue;
      ++rows;
      weights[g] = 1.0;
      double* block = values.jacobian.data() + jacobian.term(g).block_begin;
      active.ReduceBlock(g, block);
      const auto cols = jacobian.term_columns(g);
      for (size_t i = 0; i < cols.size(); ++i) rhs[cols[i]] -= block[i] * s;
    }
    if (rows == 0) break;
    normal->Assemble(jacobian, values, weights, nullptr, layout);
    normal->SetDamping(0.0, 0.0, settings.proximal);
    {
      ScopedTimer timer(&times->factorization);
      ++times->num_factorizations;
      if (cholesky->Factorize(normal->values().data()) !=
              FactorizationResult::kSuccess ||
          !cholesky->Solve(rhs.data(), rhs.data())) {
        result.message = "polish: factorisation failed";
        return result;
      }
    }
    for (int i = 0; i < n; ++i) x[i] += rhs[i];
    layout.Scatter(x.data(), &trial);
    ++result.iterations;
    result.worst_violation = Verify(problem, trial).worst;
    if (result.worst_violation <= settings.tolerance) break;
  }
  result.worst_violation = Verify(problem, trial).worst;
  if (!(result.worst_violation <= settings.tolerance)) {
    result.message = "polish did not reach the tolerance (worst violation " +
                     std::to_string(result.worst_violation) + " m)";
    return result;
  }
  for (int p = 0; p < layout.num_free_positions(); ++p) {
    double sq = 0.0;
    for (int c = 0; c < layout.dimension(); ++c) {
      const double dx =
          x[p * layout.dimension() + c] - x0[p * layout.dimension() + c];
      sq += dx * dx;
    }
    result.max_displacement = std::max(result.max_displacement, std::sqrt(sq));
  }
  result.success = true;
  *q = trial;
  return result;
}

}  // namespace vigil::internal

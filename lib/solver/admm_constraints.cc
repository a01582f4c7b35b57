#include "solver/admm_constraints.h"

#include <algorithm>
#include <cmath>

namespace vigil::internal {

bool EntersAsScalarRow(const Constraint& constraint) {
  return !constraint.separable();
}

int AdmmRows(const Constraint& constraint) {
  return EntersAsScalarRow(constraint) ? 1 : constraint.num_rows();
}

AdmmConstraints::AdmmConstraints(const Problem& problem,
                                 const StackedJacobian& jacobian,
                                 const Reachability& reachability)
    : problem_(problem), jacobian_(jacobian), reachability_(reachability) {
  int widest = 0;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const Constraint& constraint = problem.constraint(c);
    const bool scalar = EntersAsScalarRow(constraint);
    scalar_.push_back(scalar ? 1 : 0);
    row_begin_.push_back(row_begin_.back() + AdmmRows(constraint));
    if (scalar) widest = std::max(widest, constraint.num_rows());
  }
  projection_.resize(widest);
  normal_.resize(widest);
  scratch_.resize(widest);
}

void AdmmConstraints::Transform(StackedValues* values, bool jacobian,
                                std::vector<double>* w) const {
  w->resize(num_rows());
  for (int c = 0; c < num_constraints(); ++c) {
    const int begin = jacobian_.function_row_begin(c);
    const int rows = jacobian_.function_row_end(c) - begin;
    const double* d = values->d.data() + begin;
    if (!scalar(c)) {
      std::copy_n(d, rows, w->data() + row_begin_[c]);
      continue;
    }
    reachability_.Project(problem_.constraint(c), c, d, projection_.data(),
                          scratch_.data());
    double sq = 0.0;
    for (int r = 0; r < rows; ++r) {
      normal_[r] = d[r] - projection_[r];
      sq += normal_[r] * normal_[r];
    }
    const double phi = std::sqrt(sq);
    (*w)[row_begin_[c]] = phi;
    if (!jacobian) continue;
    for (int r = 0; r < rows; ++r)
      normal_[r] = phi > 0.0 ? normal_[r] / phi : 0.0;
    for (int g = jacobian_.function_term_begin(c);
         g < jacobian_.function_term_end(c); ++g) {
      const auto& term = jacobian_.term(g);
      const int k = term.num_columns;
      const double* n = normal_.data() + (term.row_begin - begin);
      double* block = values->jacobian.data() + term.block_begin;
      for (int i = 0; i < k; ++i) {
        double sum = 0.0;
        for (int r = 0; r < term.rows; ++r) sum += n[r] * block[r * k + i];
        block[i] = sum;
      }
      std::fill(block + k, block + term.rows * k, 0.0);
    }
  }
}

void AdmmConstraints::Project(const double* v, double* z) const {
  for (int c = 0; c < num_constraints(); ++c) {
    const int begin = row_begin_[c];
    if (scalar(c)) {
      z[begin] = std::min(v[begin], 0.0);
    } else {
      problem_.constraint(c).Project(v + begin, z + begin);
    }
  }
}

void AdmmConstraints::TransposeMultiplyAdd(const StackedValues& values, int c,
                                           double scale, const double* w,
                                           double* out) const {
  if (!scalar(c)) {
    jacobian_.TransposeMultiplyAdd(values, c, scale, w + row_begin_[c], out);
    return;
  }
  const double wc = scale * w[row_begin_[c]];
  if (wc == 0.0) return;
  for (int g = jacobian_.function_term_begin(c);
       g < jacobian_.function_term_end(c); ++g) {
    const auto& term = jacobian_.term(g);
    const double* block = values.jacobian.data() + term.block_begin;
    const auto columns = jacobian_.term_columns(g);
    for (size_t i = 0; i < columns.size(); ++i)
      out[columns[i]] += block[i] * wc;
  }
}

}  // namespace vigil::internal

#include "solver/normal_matrix.h"

#include <algorithm>

namespace vigil::internal {

NormalMatrix::NormalMatrix(const StackedJacobian& jacobian,
                           const VariableLayout& layout) {
  const int n = layout.num_variables();
  const int dim = layout.dimension();
  std::vector<std::vector<int>> rows_of(n);
  for (int p = 0; p < layout.num_free_positions(); ++p) {
    for (int a = 0; a < dim; ++a) {
      for (int b = a; b < dim; ++b) rows_of[p * dim + b].push_back(p * dim + a);
    }
  }
  for (int g = 0; g < jacobian.num_terms(); ++g) {
    const auto cols = jacobian.term_columns(g);
    for (size_t j = 0; j < cols.size(); ++j) {
      for (size_t i = 0; i <= j; ++i) rows_of[cols[j]].push_back(cols[i]);
    }
  }
  col_ptr_.assign(n + 1, 0);
  for (int c = 0; c < n; ++c) {
    auto& rows = rows_of[c];
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    col_ptr_[c + 1] = col_ptr_[c] + static_cast<int>(rows.size());
    row_index_.insert(row_index_.end(), rows.begin(), rows.end());
    std::vector<int>().swap(rows);
  }
  base_.assign(row_index_.size(), 0.0);
  values_ = base_;
  diagonal_.resize(n);
  for (int c = 0; c < n; ++c) diagonal_[c] = Find(c, c);
  term_pair_begin_.reserve(jacobian.num_terms() + 1);
  for (int g = 0; g < jacobian.num_terms(); ++g) {
    term_pair_begin_.push_back(static_cast<int>(pair_offsets_.size()));
    const auto cols = jacobian.term_columns(g);
    for (size_t j = 0; j < cols.size(); ++j) {
      for (size_t i = 0; i <= j; ++i) {
        pair_offsets_.push_back(Find(cols[i], cols[j]));
      }
    }
  }
  term_pair_begin_.push_back(static_cast<int>(pair_offsets_.size()));
  for (int p = 0; p < layout.num_free_positions(); ++p) {
    for (int b = 0; b < dim; ++b) {
      for (int a = 0; a <= b; ++a) {
        curvature_offsets_.push_back(Find(p * dim + a, p * dim + b));
      }
    }
  }
}

int NormalMatrix::Find(int row, int col) const {
  const auto begin = row_index_.begin() + col_ptr_[col];
  const auto end = row_index_.begin() + col_ptr_[col + 1];
  return static_cast<int>(std::lower_bound(begin, end, row) -
                          row_index_.begin());
}

void NormalMatrix::Assemble(const StackedJacobian& jacobian,
                            const StackedValues& values,
                            std::span<const double> term_weights,
                            const double* curvature,
                            const VariableLayout& layout) {
  Assemble(jacobian, values, term_weights, {}, nullptr, curvature, layout);
}

void NormalMatrix::Assemble(const StackedJacobian& jacobian,
                            const StackedValues& values,
                            std::span<const double> term_weights,
                            std::span<const unsigned char> rank_one,
                            const double* rows, const double* curvature,
                            const VariableLayout& layout,
                            std::span<const double> full_weights) {
  std::fill(base_.begin(), base_.end(), 0.0);
  for (int g = 0; g < jacobian.num_terms(); ++g) {
    double w = term_weights[g];
    const auto& term = jacobian.term(g);
    const int k = term.num_columns;
    const int* offsets = pair_offsets_.data() + term_pair_begin_[g];
    if (!rank_one.empty() && rank_one[g] != 0) {
      const double* r = rows + term.column_begin;
      if (w != 0.0) {
        for (int j = 0; j < k; ++j) {
          for (int i = 0; i <= j; ++i)
            base_[offsets[i + j * (j + 1) / 2]] += w * r[i] * r[j];
        }
      }
      w = full_weights.empty() ? 0.0 : full_weights[g];
    }
    if (w == 0.0) continue;
    const double* block = values.jacobian.data() + term.block_begin;
    for (int j = 0; j < k; ++j) {
      for (int i = 0; i <= j; ++i) {
        double sum = 0.0;
        for (int r = 0; r < term.rows; ++r) {
          sum += block[r * k + i] * block[r * k + j];
        }
        base_[*offsets++] += w * sum;
      }
    }
  }
  if (curvature != nullptr) {
    const int dim = layout.dimension();
    const int* offsets = curvature_offsets_.data();
    for (int p = 0; p < layout.num_free_positions(); ++p) {
      const double* block = curvature + layout.trajectory_offset(p) * dim;
      for (int b = 0; b < dim; ++b) {
        for (int a = 0; a <= b; ++a) base_[*offsets++] += block[a * dim + b];
      }
    }
  }
  values_ = base_;
}

void NormalMatrix::AddToDiagonal(double value) {
  for (const int k : diagonal_) base_[k] += value;
  values_ = base_;
}

void NormalMatrix::SetDamping(double scaled, double floor, double absolute,
                              const double* scale) {
  std::copy(base_.begin(), base_.end(), values_.begin());
  for (size_t i = 0; i < diagonal_.size(); ++i) {
    const int k = diagonal_[i];
    const double s = scale != nullptr ? scale[i] : 0.0;
    values_[k] += scaled * std::max({base_[k], s, floor}) + absolute;
  }
}

void NormalMatrix::MultiplyBase(const double* x, double* y) const {
  std::fill_n(y, size(), 0.0);
  for (int c = 0; c < size(); ++c) {
    for (int k = col_ptr_[c]; k < col_ptr_[c + 1]; ++k) {
      const int r = row_index_[k];
      y[r] += base_[k] * x[c];
      if (r != c) y[c] += base_[k] * x[r];
    }
  }
}

}  // namespace vigil::internal

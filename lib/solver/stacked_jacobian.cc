#include "solver/stacked_jacobian.h"

#include <algorithm>

#include "common/parallel_for.h"

namespace vigil::internal {

StackedJacobian::StackedJacobian(std::vector<const StencilFunction*> functions,
                                 const VariableLayout& layout, int num_threads)
    : functions_(std::move(functions)),
      dimension_(layout.dimension()),
      num_columns_(layout.num_variables()),
      num_threads_(std::max(1, num_threads)) {
  size_t max_inputs = 0, max_dense = 0;
  std::vector<int> columns;
  for (int f = 0; f < num_functions(); ++f) {
    const StencilFunction& fn = *functions_[f];
    for (int t = 0; t < fn.num_terms(); ++t) {
      Term term;
      term.function = f;
      term.term = t;
      term.row_begin = function_rows_.back() + fn.row_offset(t);
      term.rows = fn.term_rows(t);
      const auto stencil = fn.term_stencil(t);
      term.stencil_size = static_cast<int>(stencil.size());
      columns.clear();
      for (const PositionRef& p : stencil) {
        const int c = layout.Column(p.agent, p.step);
        for (int k = 0; c >= 0 && k < dimension_; ++k) columns.push_back(c + k);
      }
      std::sort(columns.begin(), columns.end());
      columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
      term.column_begin = static_cast<int>(term_columns_.size());
      term.num_columns = static_cast<int>(columns.size());
      term_columns_.insert(term_columns_.end(), columns.begin(), columns.end());
      term.map_begin = static_cast<int>(coordinate_map_.size());
      for (const PositionRef& p : stencil) {
        const int c = layout.Column(p.agent, p.step);
        for (int k = 0; k < dimension_; ++k) {
          coordinate_map_.push_back(
              c < 0 ? -1
                    : static_cast<int>(std::lower_bound(columns.begin(),
                                                        columns.end(), c + k) -
                                       columns.begin()));
        }
      }
      term.block_begin = num_nonzeros_;
      num_nonzeros_ += term.rows * term.num_columns;
      const size_t inputs = stencil.size() * dimension_;
      max_inputs = std::max(max_inputs, inputs);
      max_dense = std::max(max_dense, inputs * term.rows);
      terms_.push_back(term);
    }
    function_rows_.push_back(function_rows_.back() + fn.num_rows());
    function_terms_.push_back(static_cast<int>(terms_.size()));
  }
  row_ptr_.assign(num_rows() + 1, 0);
  column_index_.resize(num_nonzeros_);
  for (const Term& term : terms_) {
    for (int r = 0; r < term.rows; ++r) {
      const int begin = term.block_begin + r * term.num_columns;
      row_ptr_[term.row_begin + r + 1] = begin + term.num_columns;
      std::copy_n(term_columns_.begin() + term.column_begin, term.num_columns,
                  column_index_.begin() + begin);
    }
  }
  // Rows not written by any term (none for well-formed functions) are empty.
  for (int r = 1; r <= num_rows(); ++r) {
    row_ptr_[r] = std::max(row_ptr_[r], row_ptr_[r - 1]);
  }
  scratch_x_.assign(num_threads_, std::vector<double>(max_inputs));
  scratch_jacobian_.assign(num_threads_, std::vector<double>(max_dense));
}

void StackedJacobian::Evaluate(const Trajectory& q, bool jacobian,
                               StackedValues* out) const {
  out->d.resize(num_rows());
  if (jacobian) out->jacobian.resize(num_nonzeros_);
  // Chunks of at least 64 terms: fewer are not worth a thread.
  ParallelFor(
      num_threads_, num_terms(),
      [&](int64_t begin, int64_t end, int thread) {
        double* x = scratch_x_[thread].data();
        double* dense = scratch_jacobian_[thread].data();
        for (int64_t g = begin; g < end; ++g) {
          const Term& term = terms_[g];
          const StencilFunction& fn = *functions_[term.function];
          const auto stencil = fn.term_stencil(term.term);
          for (int s = 0; s < term.stencil_size; ++s) {
            std::copy_n(q.at(stencil[s].agent, stencil[s].step), dimension_,
                        x + s * dimension_);
          }
          fn.EvaluateTerm(term.term, x, out->d.data() + term.row_begin,
                          jacobian ? dense : nullptr);
          if (!jacobian) continue;
          const int inputs = term.stencil_size * dimension_;
          const int* map = coordinate_map_.data() + term.map_begin;
          double* block = out->jacobian.data() + term.block_begin;
          std::fill_n(block, term.rows * term.num_columns, 0.0);
          for (int r = 0; r < term.rows; ++r) {
            for (int i = 0; i < inputs; ++i) {
              if (map[i] >= 0) {
                block[r * term.num_columns + map[i]] += dense[r * inputs + i];
              }
            }
          }
        }
      },
      /*min_items_per_chunk=*/64);
}

void StackedJacobian::TransposeMultiplyAdd(const StackedValues& values, int f,
                                           double scale, const double* w,
                                           double* out) const {
  for (int r = function_rows_[f]; r < function_rows_[f + 1]; ++r) {
    const double wr = scale * w[r - function_rows_[f]];
    if (wr == 0.0) continue;
    for (int k = row_ptr_[r]; k < row_ptr_[r + 1]; ++k) {
      out[column_index_[k]] += values.jacobian[k] * wr;
    }
  }
}

}  // namespace vigil::internal

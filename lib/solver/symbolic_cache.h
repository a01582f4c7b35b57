// The symbolic analyses of the normal matrix, kept across the solves of one
// vigil::Solver: a solve whose pattern is one analysed skips the analysis
// (the ordering and elimination tree depend on the pattern only).  A solve
// can meet several patterns (constraints append terms as the iterate
// moves: a separation pair entering the broad phase), and the next solve
// of the same problem meets them again, so the cache keeps the few most
// recently used, within a memory bound.
#ifndef VIGIL_SOLVER_SYMBOLIC_CACHE_H_
#define VIGIL_SOLVER_SYMBOLIC_CACHE_H_

#include <algorithm>
#include <memory>
#include <vector>

#include "solver/normal_matrix.h"
#include "solver/sparse_cholesky.h"

namespace vigil::internal {

class SymbolicCache {
 public:
  // Patterns kept at most, the current one included.
  static constexpr int kMaxPatterns = 4;
  // The patterns kept besides the current one take at most this times the
  // current one's bytes: patterns within a factor 2 of the current one all
  // stay (a solve's patterns grow by a few terms), while a small current
  // pattern does not keep alive a large one the solve has left.
  static constexpr double kMaxRetainedShare = 2.0 * (kMaxPatterns - 1);

  SymbolicCache() { entries_.emplace_back(); }

  // Makes the analysed pattern (col_ptr, row_index) current when the cache
  // holds it; true when it does.
  bool Reuse(const std::vector<int>& col_ptr,
             const std::vector<int>& row_index) {
    const auto found =
        std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) {
          return e.analysed && e.col_ptr == col_ptr && e.row_index == row_index;
        });
    if (found == entries_.end()) return false;
    std::rotate(entries_.begin(), found, found + 1);
    return true;
  }
  // Makes the pattern current, analysing it unless the cache holds it
  // (evicting the least recently used pattern when full); true when it
  // analysed.
  bool Analyze(const std::vector<int>& col_ptr,
               const std::vector<int>& row_index) {
    if (Reuse(col_ptr, row_index)) return false;
    if (entries_.front().analysed) {
      if (static_cast<int>(entries_.size()) == kMaxPatterns)
        entries_.pop_back();
      entries_.emplace(entries_.begin());
    }
    Entry& entry = entries_.front();
    const int n = static_cast<int>(col_ptr.size()) - 1;
    if (n > 0) entry.cholesky->Analyze(n, col_ptr.data(), row_index.data());
    entry.col_ptr = col_ptr;
    entry.row_index = row_index;
    entry.analysed = true;
    EvictOverBudget();
    return true;
  }
  bool Reuse(const NormalMatrix& normal) {
    return Reuse(normal.col_ptr(), normal.row_index());
  }
  bool Analyze(const NormalMatrix& normal) {
    return Analyze(normal.col_ptr(), normal.row_index());
  }

  // The current pattern's factorisation (not yet analysed before the first
  // Analyze).
  SparseCholesky& cholesky() { return *entries_.front().cholesky; }
  int num_patterns() const {
    return static_cast<int>(
        std::count_if(entries_.begin(), entries_.end(),
                      [](const Entry& e) { return e.analysed; }));
  }
  // What the kept patterns hold: their patterns and the factors their
  // analyses predict (values and row indices).
  double bytes() const {
    double sum = 0.0;
    for (const Entry& e : entries_) sum += e.bytes();
    return sum;
  }

 private:
  struct Entry {
    std::unique_ptr<SparseCholesky> cholesky =
        std::make_unique<SparseCholesky>();
    bool analysed = false;
    std::vector<int> col_ptr, row_index;  // the pattern `cholesky` analysed

    double bytes() const {
      if (!analysed) return 0.0;
      const double pattern =
          static_cast<double>(col_ptr.size() + row_index.size()) * sizeof(int);
      const double n = static_cast<double>(col_ptr.size()) - 1.0;
      const double factor = n > 0.0 ? cholesky->figures().factor_nonzeros *
                                          (sizeof(double) + sizeof(int))
                                    : 0.0;
      return pattern + factor;
    }
  };

  // Drops the least recently used patterns while the retained ones exceed
  // their share of the current one's bytes.
  void EvictOverBudget() {
    const double limit = kMaxRetainedShare * entries_.front().bytes();
    while (entries_.size() > 1 && bytes() - entries_.front().bytes() > limit) {
      entries_.pop_back();
    }
  }

  std::vector<Entry> entries_;  // most recently used first; front = current
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_SYMBOLIC_CACHE_H_

// SymbolicCache: the analysed patterns a vigil::Solver keeps across its
// solves, and the analyses they save.
#include "solver/symbolic_cache.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "support/solver_methods.h"
#include "vigil/scenario.h"
#include "vigil/solver.h"

namespace vigil {
namespace {

Scenario Mixed() {
  return LoadScenario(std::string(VIGIL_SOURCE_DIR) +
                      "/bench/suite/problems/kinds/mixed-2d.yaml");
}

using internal::SymbolicCache;

// The upper triangle of an n x n tridiagonal pattern (dense when `dense`).
struct Pattern {
  std::vector<int> col_ptr, row_index;
};
Pattern Banded(int n, bool dense = false) {
  Pattern p;
  p.col_ptr.push_back(0);
  for (int j = 0; j < n; ++j) {
    for (int i = dense ? 0 : std::max(0, j - 1); i <= j; ++i) {
      p.row_index.push_back(i);
    }
    p.col_ptr.push_back(static_cast<int>(p.row_index.size()));
  }
  return p;
}

bool Analyze(SymbolicCache* cache, const Pattern& p) {
  return cache->Analyze(p.col_ptr, p.row_index);
}

TEST(SymbolicCache, KeepsTheMostRecentlyUsedPatterns) {
  SymbolicCache cache;
  EXPECT_EQ(cache.num_patterns(), 0);
  const int max = SymbolicCache::kMaxPatterns;
  for (int n = 10; n < 10 + max; ++n) EXPECT_TRUE(Analyze(&cache, Banded(n)));
  EXPECT_EQ(cache.num_patterns(), max);
  for (int n = 10; n < 10 + max; ++n) {
    EXPECT_FALSE(Analyze(&cache, Banded(n))) << n;  // all kept
    EXPECT_EQ(cache.cholesky().size(), n);          // and made current
  }
  // One more evicts the least recently used: 10 (the order of use above).
  EXPECT_TRUE(Analyze(&cache, Banded(10 + max)));
  EXPECT_EQ(cache.num_patterns(), max);
  EXPECT_FALSE(Analyze(&cache, Banded(10 + max - 1)));
  EXPECT_TRUE(Analyze(&cache, Banded(10)));
}

TEST(SymbolicCache, ReuseSwitchesWithoutAnalysing) {
  SymbolicCache cache;
  const Pattern a = Banded(20), b = Banded(30);
  EXPECT_FALSE(cache.Reuse(a.col_ptr, a.row_index));
  Analyze(&cache, a);
  Analyze(&cache, b);
  EXPECT_TRUE(cache.Reuse(a.col_ptr, a.row_index));
  EXPECT_EQ(cache.cholesky().size(), 20);
  // Same size, another pattern: not a match.
  const Pattern dense = Banded(20, true);
  EXPECT_FALSE(cache.Reuse(dense.col_ptr, dense.row_index));
  EXPECT_EQ(cache.cholesky().size(), 20);
}

// The patterns kept besides the current one hold at most
// kMaxRetainedShare times its bytes: a small current pattern does not keep
// a large one the solve has left.
TEST(SymbolicCache, MemoryBoundEvictsLargePatterns) {
  SymbolicCache cache;
  Analyze(&cache, Banded(200, true));  // nnz(L) = 20 100
  const double large = cache.bytes();
  EXPECT_GT(large, 20100.0 * sizeof(double));
  Analyze(&cache, Banded(10));
  EXPECT_EQ(cache.num_patterns(), 1);
  EXPECT_LT(cache.bytes(), large / 100);
  // Similar patterns share the cache up to kMaxPatterns.
  for (int n = 11; n < 10 + SymbolicCache::kMaxPatterns; ++n) {
    Analyze(&cache, Banded(n));
  }
  EXPECT_EQ(cache.num_patterns(), SymbolicCache::kMaxPatterns);
}

class SecondSolve : public ::testing::TestWithParam<SolverMethod> {};

// The outer iterations add separation terms (lazy broad phase), so one
// cold solve meets the start's pattern and grown ones: the second cold solve
// of the same problem by the same Solver finds all of them analysed.
TEST_P(SecondSolve, OfTheSameProblemAnalysesNothing) {
  Scenario s = Mixed();
  SolverOptions options = s.solver;
  options.method = GetParam();
  Solver solver;
  ASSERT_EQ(solver.Setup(options, &s.problem), "");
  Trajectory first = s.problem.StraightLine(), second = first;
  SolverSummary a, b;
  solver.Solve(&first, &a);
  solver.Solve(&second, &b);
  EXPECT_GE(a.num_analyses, 1);
  EXPECT_EQ(b.num_analyses, 0);
  // The analyses saved change nothing in the solve.
  EXPECT_EQ(b.status, a.status);
  EXPECT_EQ(b.iterations, a.iterations);
  EXPECT_EQ(second.data(), first.data());
}

INSTANTIATE_TEST_SUITE_P(SymbolicCache, SecondSolve, testing::kEveryMethod,
                         testing::MethodName);

}  // namespace
}  // namespace vigil

// SparseCholesky factorises the chosen ordering's matrix, built once, in
// CHOLMOD's natural ordering: its solutions must be those of CHOLMOD
// factorising the caller's matrix with the same ordering, bit for bit, for
// simplicial and supernodal factors, after refactorisations with new values
// and for each ordering.
#include "solver/sparse_cholesky.h"

#include <cholmod.h>
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace vigil::internal {
namespace {

struct UpperCsc {
  int n = 0;
  std::vector<int> col_ptr{0}, row_index;
  std::vector<double> values;
};

// A random SPD matrix: `couplings` random off-diagonal entries per column
// (symmetric) plus a band, diagonally dominant.
UpperCsc RandomSpd(int n, int couplings, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<std::set<int>> rows(n);  // upper: row < column
  for (int j = 1; j < n; ++j) rows[j].insert(j - 1);
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < couplings; ++k) {
      const int i = pick(rng);
      if (i != j) rows[std::max(i, j)].insert(std::min(i, j));
    }
  }
  UpperCsc a;
  a.n = n;
  std::vector<double> diagonal(n, 1.0);
  for (int j = 0; j < n; ++j) {
    for (const int i : rows[j]) {
      a.row_index.push_back(i);
      const double v = value(rng);
      a.values.push_back(v);
      diagonal[i] += std::abs(v);
      diagonal[j] += std::abs(v);
    }
    a.row_index.push_back(j);
    a.values.push_back(0.0);  // set below
    a.col_ptr.push_back(static_cast<int>(a.row_index.size()));
  }
  for (int j = 0; j < n; ++j) a.values[a.col_ptr[j + 1] - 1] = diagonal[j];
  return a;
}

// CHOLMOD on the caller's matrix, with SparseCholesky's settings; returns
// the solutions for each of `values_sets` and whether the factor was
// supernodal.
std::pair<std::vector<std::vector<double>>, bool> Reference(
    const UpperCsc& a, const std::vector<std::vector<double>>& values_sets,
    const std::vector<double>& b, int ordering) {
  cholmod_common c;
  cholmod_start(&c);
  c.supernodal = CHOLMOD_AUTO;
  c.final_ll = 1;
  c.quick_return_if_not_posdef = 1;
  c.print = 0;
  if (ordering >= 0) {
    c.nmethods = 1;
    c.method[0].ordering = ordering;
  }
  const int nnz = a.col_ptr[a.n];
  cholmod_sparse* m =
      cholmod_allocate_sparse(a.n, a.n, nnz, 1, 1, 1, CHOLMOD_REAL, &c);
  std::memcpy(m->p, a.col_ptr.data(), (a.n + 1) * sizeof(int));
  std::memcpy(m->i, a.row_index.data(), nnz * sizeof(int));
  cholmod_factor* l = cholmod_analyze(m, &c);
  const bool super = l->is_super;
  cholmod_dense* rhs = cholmod_zeros(a.n, 1, CHOLMOD_REAL, &c);
  std::memcpy(rhs->x, b.data(), a.n * sizeof(double));
  std::vector<std::vector<double>> out;
  for (const auto& values : values_sets) {
    std::memcpy(m->x, values.data(), nnz * sizeof(double));
    cholmod_factorize(m, l, &c);
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, l, rhs, &c);
    const double* xv = static_cast<const double*>(x->x);
    out.emplace_back(xv, xv + a.n);
    cholmod_free_dense(&x, &c);
  }
  cholmod_free_dense(&rhs, &c);
  cholmod_free_factor(&l, &c);
  cholmod_free_sparse(&m, &c);
  cholmod_finish(&c);
  return {out, super};
}

// Solutions of SparseCholesky for the same values.
std::vector<std::vector<double>> Ours(
    const UpperCsc& a, const std::vector<std::vector<double>>& values_sets,
    const std::vector<double>& b, Ordering ordering) {
  SparseCholesky cholesky;
  EXPECT_TRUE(
      cholesky.Analyze(a.n, a.col_ptr.data(), a.row_index.data(), ordering));
  std::vector<std::vector<double>> out;
  for (const auto& values : values_sets) {
    EXPECT_EQ(cholesky.Factorize(values.data()), FactorizationResult::kSuccess);
    std::vector<double> x(a.n);
    EXPECT_TRUE(cholesky.Solve(b.data(), x.data()));
    out.push_back(x);
  }
  return out;
}

// The matrix's values, then the same pattern with the diagonal raised.
std::vector<std::vector<double>> TwoValueSets(const UpperCsc& a) {
  std::vector<double> raised = a.values;
  for (int j = 0; j < a.n; ++j) raised[a.col_ptr[j + 1] - 1] *= 1.5;
  return {a.values, raised};
}

std::vector<double> RightHandSide(int n) {
  std::vector<double> b(n);
  for (int i = 0; i < n; ++i) b[i] = std::sin(1.0 + i);
  return b;
}

void ExpectSameBits(const std::vector<std::vector<double>>& x,
                    const std::vector<std::vector<double>>& y) {
  ASSERT_EQ(x.size(), y.size());
  for (size_t k = 0; k < x.size(); ++k) {
    ASSERT_EQ(x[k].size(), y[k].size());
    EXPECT_EQ(
        0, std::memcmp(x[k].data(), y[k].data(), x[k].size() * sizeof(double)))
        << "solve " << k;
  }
}

// The default ordering on `a`, whose factor CHOLMOD makes supernodal or
// not as `super` says.
void ExpectDefaultMatchesCholmod(const UpperCsc& a, bool super) {
  const auto sets = TwoValueSets(a);
  const auto b = RightHandSide(a.n);
  const auto [expected, was_super] = Reference(a, sets, b, -1);
  EXPECT_EQ(was_super, super);
  ExpectSameBits(Ours(a, sets, b, Ordering::kDefault), expected);
}

TEST(SparseCholeskyPermuted, SimplicialMatchesCholmodBitForBit) {
  ExpectDefaultMatchesCholmod(RandomSpd(300, 0, 1), false);  // a band
}

TEST(SparseCholeskyPermuted, SupernodalMatchesCholmodBitForBit) {
  // Random couplings fill in.
  ExpectDefaultMatchesCholmod(RandomSpd(600, 4, 2), true);
}

TEST(SparseCholeskyPermuted, EachOrderingMatchesCholmod) {
  const UpperCsc a = RandomSpd(400, 2, 3);
  const auto sets = TwoValueSets(a);
  const auto b = RightHandSide(a.n);
  const std::pair<Ordering, int> orderings[] = {
      {Ordering::kAmd, CHOLMOD_AMD},
      {Ordering::kMetis, CHOLMOD_METIS},
      {Ordering::kNatural, CHOLMOD_NATURAL}};
  for (const auto& [ours, theirs] : orderings) {
    ExpectSameBits(Ours(a, sets, b, ours), Reference(a, sets, b, theirs).first);
  }
}

}  // namespace
}  // namespace vigil::internal

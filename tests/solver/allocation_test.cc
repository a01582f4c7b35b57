// The Jacobian of all D is assembled sparse from the functors (offsets into
// the final storage computed once; no allocation per iteration).  After a
// first iteration has sized every buffer, the q-step's inner loop
// (evaluation, Jacobian and normal-matrix assembly, CHOLMOD factorisation
// and solve, trial steps) allocates nothing.
// Heap allocations are counted by tests/support/heap_counter.cc (malloc too,
// except under AddressSanitizer, where only operator new is counted).
#include <gtest/gtest.h>

#include <vector>

#include "support/heap_counter.h"
#include "support/small_problems.h"
#include "support/solver_structure.h"

using vigil::test_support::allocations;
using vigil::test_support::counting;

namespace vigil::internal {
namespace {

// Every built-in kind the q-step meets: travel, bounds, a zone, a meeting
// and a waypoint (scalar rows), path energy (least squares) and the
// information objective (curvature blocks).
Problem EveryKind() {
  Problem problem(2, 40, 0.7);
  problem.AddAgent(testing::MakeAgent("a", {0, 0}, {8, 8}));
  problem.AddAgent(testing::MakeAgent("b", {8, 0}, {0, 8}));
  problem.AddBounds("map", Eigen::Vector2d(-1, -1), Eigen::Vector2d(9, 9));
  problem.AddZone(
      "box", ConvexZone::Box(Eigen::Vector2d(3, 3), Eigen::Vector2d(5, 5)));
  problem.AddMeeting("meet", 0, 1, StepWindow{15, 25}, 0.3);
  problem.AddWaypoint("visit", Eigen::Vector2d(6, 2), 0.2, StepWindow{0, 40});
  testing::AddPathEnergy(&problem);
  testing::AddInformation(&problem, {0, 0}, {8, 8});
  return problem;
}

// The solver's structures for EveryKind() on `threads` threads.
struct Fixture {
  explicit Fixture(int threads)
      : problem(EveryKind()),
        s(&problem, threads),
        normal(*s.jacobian, s.layout) {
    EXPECT_TRUE(cholesky.Analyze(normal.size(), normal.col_ptr().data(),
                                 normal.row_index().data()));
    weights.assign(s.jacobian->num_terms(), 0.7);
    rhs.assign(normal.size(), 1.0);
    x.assign(normal.size(), 0.0);
  }
  // Evaluation, Jacobian (with the scalar rows' transform) and normal
  // matrix of one inner iteration.
  void Assemble() {
    s.jacobian->Evaluate(s.q, true, &s.values);
    s.rows->Transform(&s.values, true, &w);
    normal.Assemble(*s.jacobian, s.values, weights, nullptr, s.layout);
    normal.AddToDiagonal(0.1);
    normal.SetDamping(1e-4, 1e-12, 0.0);
  }
  void FactorizeAndSolve() {
    EXPECT_EQ(cholesky.Factorize(normal.values().data()),
              FactorizationResult::kSuccess);
    EXPECT_TRUE(cholesky.Solve(rhs.data(), x.data()));
  }
  Problem problem;
  Structure s;
  NormalMatrix normal;
  SparseCholesky cholesky;
  std::vector<double> weights, rhs, x, w;
};

// Heap allocations of five calls of f after two that size the buffers.
template <class F>
long AllocationsOf(F f) {
  f();
  f();
  allocations = 0;
  counting = true;
  for (int k = 0; k < 5; ++k) f();
  counting = false;
  return allocations;
}

TEST(Allocation, AssemblyDoesNotAllocateOnOneThread) {
  Fixture f(1);
  EXPECT_EQ(AllocationsOf([&] { f.Assemble(); }), 0);
}

// With two threads the assembly runs on the process's worker pool
// (lib/common/worker_pool.h), whose threads start once: starting threads
// per call would allocate on every Jacobian evaluation.
TEST(Allocation, AssemblyDoesNotAllocateOnTwoThreads) {
  Fixture f(2);
  EXPECT_EQ(AllocationsOf([&] { f.Assemble(); }), 0);
}

// CHOLMOD itself allocates inside every cholmod_factorize and
// cholmod_solve2 call (its own work blocks), which Vigil cannot avoid; it
// already factorises a pre-permuted pattern, so no copy of the matrix is
// made.  What Vigil controls is that nothing grows: every call costs the
// same.
TEST(Allocation, FactorizeAndSolveAllocateAFixedCountPerCall) {
  Fixture f(1);
  f.Assemble();
  f.FactorizeAndSolve();  // first call: workspace sized
  const long one = AllocationsOf([&] { f.FactorizeAndSolve(); });
  const long three = AllocationsOf([&] {
    for (int i = 0; i < 3; ++i) f.FactorizeAndSolve();
  });
  EXPECT_EQ(three, 3 * one);
}

// Whole q-steps (Levenberg-Marquardt with trials and damping changes, the
// duals changing between them as ADMM changes them) allocate nothing but
// what CHOLMOD allocates per factorisation (measured above, in isolation).
TEST(Allocation, QStepsAllocateOnlyInsideCholmod) {
  Fixture f(1);
  f.Assemble();
  const long per_factorization =
      AllocationsOf([&] { f.FactorizeAndSolve(); }) / 5;
  SolverOptions options;
  PhaseTimes times;
  QStepSolver solver(f.problem, f.s.layout, options, &times);
  solver.Bind(f.s.jacobian.get(), f.s.rows.get(), &f.normal, &f.cholesky);
  std::vector<double> rho(f.problem.num_constraints(), 0.5);
  std::vector<double> u(f.s.rows->num_rows(), 0.0);
  Trajectory q = f.s.q;
  int steps = 0, k = 0, factorizations = 0;
  const long counted = AllocationsOf([&] {
    for (size_t r = 0; r < u.size(); ++r) u[r] += 0.01 * ((r + k) % 3);
    ++k;
    const int before = times.num_factorizations;
    const QStepResult result = solver.Run(rho, u, &q);
    EXPECT_FALSE(result.numerical_failure) << result.message;
    if (counting) {
      steps += result.iterations;
      factorizations += times.num_factorizations - before;
    }
  });
  EXPECT_GT(steps, 0);
  EXPECT_GT(factorizations, 0);
  EXPECT_EQ(counted, per_factorization * factorizations)
      << per_factorization << " per factorisation";
}

}  // namespace
}  // namespace vigil::internal

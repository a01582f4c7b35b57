// How much memory a solve will need, before it allocates anything.
//
//   const vigil::MemoryEstimate m = vigil::EstimateMemory(problem, options);
//   if (m.total > limit) refuse(m.Describe());
//
// The estimate walks the problem's structure once (every constraint term's
// stencil, the map's size), allocating nothing proportional to the problem
// but one constraint's copy at a time (Constraint::Clone, to learn whether
// the solver copies it), and predicts the bytes that vigil::Solve() allocates
// for each part of its work.  It is meant for a limit such as
// SolverOptions::max_memory_bytes or `vigil solve --max-memory`: compare
// `total` with the limit and refuse with Describe() in the message.  Accuracy,
// measured against the peak resident memory of real solves: docs/robustness.md
// (tests/robustness/ memory_estimate_test.cc keeps it within a factor of 3
// either way).
#ifndef VIGIL_MEMORY_ESTIMATE_H_
#define VIGIL_MEMORY_ESTIMATE_H_

#include <cstdint>
#include <string>

#include "vigil/problem.h"
#include "vigil/solver.h"

namespace vigil {

// Bytes by part of the solver's working set; `total` is their sum.
struct MemoryEstimate {
  // Iterate copies (current, trial, last finite) and per-variable vectors
  // (gradients, steps).
  std::int64_t trajectory = 0;
  // z, z_prev, u, targets, residuals per ADMM row (a separable constraint's
  // rows; one row per union constraint such as a meeting or a waypoint).
  std::int64_t admm_vectors = 0;
  // The stacked Jacobian: pattern, values of the current and trial
  // evaluations, D values, per-term bookkeeping.
  std::int64_t jacobian = 0;
  // The Gauss-Newton normal matrix (upper triangle): pattern, values, the
  // term-to-entry offsets, and the pattern's transient build lists.
  std::int64_t normal_matrix = 0;
  // The sparse Cholesky factor, by the bound kCholeskyFillBound x the
  // normal matrix's entries, plus CHOLMOD's per-column workspace.
  std::int64_t cholesky_factor = 0;
  // The information objective's per-evaluation workspace (one event per
  // measured position and map location within the sensor range) and the
  // curvature blocks.
  std::int64_t objective = 0;
  // The solver's own copies of the constraints whose terms change
  // (Problem::CopyForSolving clones them; the others are shared): their
  // term lists (stencils, term and row offsets).
  std::int64_t solver_copy = 0;
  std::int64_t total = 0;

  // Counts behind the figures.
  std::int64_t num_variables = 0;
  std::int64_t admm_rows = 0, jacobian_rows = 0;
  std::int64_t jacobian_nonzeros = 0;
  std::int64_t normal_nonzeros = 0;  // upper bound: pairs not merged
  std::int64_t objective_events = 0;

  // One line, e.g. "about 1.2 GiB (trajectory 10 MiB, admm 20 MiB, ...)".
  std::string Describe() const;
};

// Fill bound of the Cholesky factor: nnz(L) <= kCholeskyFillBound x nnz of
// the normal matrix's upper triangle.  With the fill-reducing ordering the
// per-agent chains (travel, zones, bounds) factor without fill and the
// cliques of meetings and waypoints are already dense; fill comes from the
// cycles that couplings between agents close.  The bound is empirical, a
// margin over the ratios measured on generated problems (docs/robustness.md).
inline constexpr double kCholeskyFillBound = 4.0;

// Bytes that Solve(options, &problem, ...) will need for its working set
// (see MemoryEstimate), not counting the problem itself, which the caller
// already holds.  Terms that constraints append during the solve
// (Constraint::UpdateTerms, e.g. separation pairs that come close) are not
// known in advance: only the terms present now are counted.
MemoryEstimate EstimateMemory(const Problem& problem,
                              const SolverOptions& options);

// A lower bound of EstimateMemory() from the sizes alone, before a problem
// is built: the trajectory part for `agents` x (horizon + 1) free positions,
// the travel rows' ADMM vectors, and `map_locations` locations.  For
// refusing a file that claims a huge size before allocating for it.
std::int64_t MinimumSolveBytes(std::int64_t agents, std::int64_t horizon,
                               int dimension, std::int64_t map_locations);

// "1.2 GiB", "512 B".
std::string DescribeBytes(std::int64_t bytes);

// The memory this process may use, in bytes: the machine's physical memory
// (sysconf), or the process's address-space or data limit (getrlimit) when
// smaller; 0 when unknown.
std::int64_t MachineMemoryBytes();

}  // namespace vigil

#endif  // VIGIL_MEMORY_ESTIMATE_H_

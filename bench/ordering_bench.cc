// Fill-reducing orderings of the q-step's normal matrix on the generated
// family: for each ordering CHOLMOD offers (AMD, METIS, NESDIS, natural =
// agent-major blocks, a step-major interleave of the agents, CHOLMOD's
// default strategy and the flop-count choice among them), the symbolic
// analysis' time, nnz(L) and flop count, and the numeric factorisation's
// time, in CPU seconds of the process.  The matrix is assembled as in
// solver_bench at the straight-line start.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <string>
#include <utility>
#include <vector>

#include "bench_problems.h"
#include "solver/sparse_cholesky.h"

namespace vigil::bench {
namespace {

using internal::Ordering;
using internal::SparseCholesky;

// Variables step-major: every agent's step 1, then step 2, ... (the
// variables are agent-major, `dimension` per free position).
std::vector<int> StepMajor(const Problem& problem) {
  const int dim = problem.dimension();
  std::vector<std::pair<int, int>> key;  // (step, first variable)
  for (int a = 0; a < problem.num_agents(); ++a) {
    for (int j = 0; j <= problem.horizon(); ++j) {
      const int v = problem.VariableIndex(a, j);
      if (v >= 0) key.emplace_back(j, v);
    }
  }
  std::stable_sort(key.begin(), key.end());
  std::vector<int> perm;
  for (const auto& [step, v] : key) {
    for (int c = 0; c < dim; ++c) perm.push_back(v + c);
  }
  return perm;
}

// Process CPU seconds (CHOLMOD's BLAS may run threads of its own).
double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Orderings that would need more are analysed but not factorised.
constexpr double kMaxFactorFlops = 2e12;

// range(2): the Ordering; kGiven is the step-major interleave, and kBest
// tries it too.
void BM_Ordering(benchmark::State& state) {
  BenchProblem& p = GetProblem(state.range(0), state.range(1));
  Assembled m(p);
  m.Assemble();
  const auto ordering = static_cast<Ordering>(state.range(2));
  const std::vector<int> perm =
      ordering == Ordering::kGiven || ordering == Ordering::kBest
          ? StepMajor(m.problem)
          : std::vector<int>();
  SparseCholesky cholesky;
  double analysis = 0.0, factor = 0.0;
  for (auto _ : state) {
    double start = CpuSeconds();
    if (!cholesky.Analyze(m.normal.size(), m.normal.col_ptr().data(),
                          m.normal.row_index().data(), ordering, perm)) {
      state.SkipWithError(cholesky.last_error().c_str());
      return;
    }
    analysis = CpuSeconds() - start;
    if (cholesky.figures().flops > kMaxFactorFlops) continue;
    start = CpuSeconds();
    if (cholesky.Factorize(m.normal.values().data()) !=
        internal::FactorizationResult::kSuccess) {
      state.SkipWithError("factorisation failed");
      return;
    }
    factor = CpuSeconds() - start;
  }
  const double agent_steps =
      static_cast<double>(m.problem.num_agents()) * m.problem.horizon();
  state.counters["analysis_cpu_s"] = analysis;
  state.counters["factor_cpu_s"] = factor;  // 0: not factorised
  state.counters["factor_ns_per_agent_step"] = factor / agent_steps * 1e9;
  state.counters["lnz"] = cholesky.figures().factor_nonzeros;
  state.counters["gflop"] = cholesky.figures().flops * 1e-9;
  state.counters["fill"] =
      cholesky.figures().factor_nonzeros / m.normal.num_nonzeros();
  if (factor > 0.0) {
    state.counters["gflop_per_s"] = cholesky.figures().flops * 1e-9 / factor;
  }
  state.SetLabel(cholesky.figures().ordering);
}

void Sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"agents", "steps", "ordering"});
  for (const auto& [agents, steps] :
       {std::pair{3, 40}, {30, 300}, {100, 1000}, {300, 1000}, {1000, 1000}}) {
    for (const Ordering o :
         {Ordering::kDefault, Ordering::kAmd, Ordering::kMetis,
          Ordering::kNesdis, Ordering::kNatural, Ordering::kGiven,
          Ordering::kBest}) {
      // The agent-block orderings fill 15-140x at 100x1000 already; at
      // 1000x1000 their symbolic factor alone would not fit in memory.
      const bool block = o == Ordering::kNatural || o == Ordering::kGiven ||
                         o == Ordering::kBest;
      if (block && agents > 300) continue;
      b->Args({agents, steps, static_cast<int>(o)});
    }
  }
}

BENCHMARK(BM_Ordering)
    ->Apply(Sizes)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vigil::bench

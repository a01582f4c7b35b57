// The solver's phases on generated scenarios (zones, meetings, waypoints,
// map with a 3 m sensor range): Jacobian evaluation, normal-matrix assembly,
// CHOLMOD's one-time analysis and its numeric factorisation, one ADMM
// iteration, the verifier, and a complete solve.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "bench_problems.h"
#include "solver/normal_matrix.h"
#include "solver/sparse_cholesky.h"
#include "solver/stacked_jacobian.h"
#include "solver/variable_layout.h"
#include "vigil/solver.h"
#include "vigil/verifier.h"

namespace vigil::bench {
namespace {

using internal::SparseCholesky;

void SetSizeCounters(benchmark::State& state, const Assembled& a) {
  state.counters["variables"] = a.layout.num_variables();
  state.counters["rows"] = a.jacobian.num_rows();
  state.counters["normal_nnz"] = a.normal.num_nonzeros();
  const double agent_steps =
      static_cast<double>(a.problem.num_agents()) * a.problem.horizon();
  state.counters["s_per_agent_step"] = benchmark::Counter(
      agent_steps, benchmark::Counter::kIsIterationInvariantRate |
                       benchmark::Counter::kInvert);
}

// Times step(problem, assembled) on the benchmark's size, with the size
// counters.
template <class Step>
void TimeOnAssembled(benchmark::State& state, Step step) {
  BenchProblem& p = GetProblem(state.range(0), state.range(1));
  Assembled a(p);
  for (auto _ : state) {
    step(p, a);
    benchmark::ClobberMemory();
  }
  SetSizeCounters(state, a);
}

void BM_JacobianEvaluation(benchmark::State& state) {
  TimeOnAssembled(state, [](BenchProblem& p, Assembled& a) {
    a.jacobian.Evaluate(p.straight, true, &a.values);
  });
}

void BM_NormalAssembly(benchmark::State& state) {
  TimeOnAssembled(state, [](BenchProblem&, Assembled& a) { a.Assemble(); });
}

void BM_CholmodAnalysis(benchmark::State& state) {
  BenchProblem& p = GetProblem(state.range(0), state.range(1));
  Assembled a(p);
  for (auto _ : state) {
    SparseCholesky cholesky;
    benchmark::DoNotOptimize(cholesky.Analyze(a.normal.size(),
                                              a.normal.col_ptr().data(),
                                              a.normal.row_index().data()));
  }
  SetSizeCounters(state, a);
}

void BM_CholmodFactorization(benchmark::State& state) {
  BenchProblem& p = GetProblem(state.range(0), state.range(1));
  Assembled a(p);
  a.Assemble();
  SparseCholesky cholesky;
  if (!cholesky.Analyze(a.normal.size(), a.normal.col_ptr().data(),
                        a.normal.row_index().data())) {
    state.SkipWithError("analysis failed");
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(cholesky.Factorize(a.normal.values().data()));
  }
  SetSizeCounters(state, a);
}

// The share of the wall time on the solver's phase clocks, and the
// largest phases.
void SetPhaseCounters(benchmark::State& state, const SolverSummary& s) {
  state.counters["timed_fraction"] = s.TimedSeconds() / s.total_seconds;
  state.counters["total_s"] = s.total_seconds;
  state.counters["objective_s"] = s.objective_seconds;
  state.counters["factorization_s"] = s.factorization_seconds;
  state.counters["analysis_s"] = s.analysis_seconds;
  state.counters["verifier_s"] = s.verifier_seconds;
  state.counters["polish_s"] = s.polish_seconds;
  state.counters["finish_s"] = s.finish_seconds;
}

// Seconds per ADMM iteration over a 5-iteration solve, from the solver's own
// clock, the one-time CHOLMOD analysis excluded.
void BM_AdmmIteration(benchmark::State& state) {
  BenchProblem& p = GetProblem(state.range(0), state.range(1));
  SolverOptions options = p.scenario.solver;
  options.max_iterations = 5;
  double per_iteration = 0.0;
  SolverSummary summary;
  for (auto _ : state) {
    Trajectory q = p.straight;
    Solve(options, &p.scenario.problem, &q, &summary);
    per_iteration = (summary.total_seconds - summary.analysis_seconds) /
                    std::max(1, summary.iterations);
  }
  state.counters["seconds_per_iteration"] = per_iteration;
  SetPhaseCounters(state, summary);
}

long PeakRssMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}

// The scenario's solver options, with time_limit_seconds (wall clock) from
// $VIGIL_BENCH_TIME_LIMIT when that is set: the largest sizes need a cap.
SolverOptions CompleteSolveOptions(const BenchProblem& p) {
  SolverOptions options = p.scenario.solver;
  if (const char* limit = std::getenv("VIGIL_BENCH_TIME_LIMIT")) {
    options.time_limit_seconds = std::strtod(limit, nullptr);
  }
  return options;
}

void BM_CompleteSolve(benchmark::State& state) {
  BenchProblem& p = GetProblem(state.range(0), state.range(1));
  const SolverOptions options = CompleteSolveOptions(p);
  SolverSummary summary;
  double worst = 0.0;
  for (auto _ : state) {
    Trajectory q = p.straight;
    Solve(options, &p.scenario.problem, &q, &summary);
    worst = Verify(p.scenario.problem, q).worst;
  }
  state.counters["iterations"] = summary.iterations;
  state.counters["inner_iterations"] = summary.inner_iterations;
  state.counters["converged"] = summary.status == SolverStatus::kConverged;
  state.counters["worst_violation"] = worst;
  state.counters["objective"] = summary.final_objective;
  state.counters["initial_objective"] = summary.initial_objective;
  state.counters["analyses"] = summary.num_analyses;
  state.counters["factorizations"] = summary.num_factorizations;
  state.counters["peak_rss_mb"] = static_cast<double>(PeakRssMegabytes());
  SetPhaseCounters(state, summary);
  state.SetLabel(std::string(ToString(summary.status)));
}

// The independent verifier on the straight-line start: every measure of
// every constraint (the zones' once dominated at scale).
void BM_Verify(benchmark::State& state) {
  BenchProblem& p = GetProblem(state.range(0), state.range(1));
  double worst = 0.0;
  for (auto _ : state) {
    worst = Verify(p.scenario.problem, p.straight).worst;
    benchmark::DoNotOptimize(worst);
  }
  state.counters["worst_violation"] = worst;
  state.counters["s_per_agent_step"] =
      benchmark::Counter(static_cast<double>(p.scenario.problem.num_agents()) *
                             p.scenario.problem.horizon(),
                         benchmark::Counter::kIsIterationInvariantRate |
                             benchmark::Counter::kInvert);
}

#define VIGIL_SIZES             \
  ArgNames({"agents", "steps"}) \
      ->Args({3, 40})           \
      ->Args({10, 100})         \
      ->Args({30, 300})         \
      ->Args({100, 1000})       \
      ->Args({300, 1000})       \
      ->Args({1000, 1000})      \
      ->Unit(benchmark::kMillisecond)

BENCHMARK(BM_JacobianEvaluation)->VIGIL_SIZES;
BENCHMARK(BM_NormalAssembly)->VIGIL_SIZES;
BENCHMARK(BM_CholmodAnalysis)->VIGIL_SIZES->Iterations(1);
BENCHMARK(BM_CholmodFactorization)->VIGIL_SIZES;
BENCHMARK(BM_AdmmIteration)->VIGIL_SIZES->Iterations(1);
BENCHMARK(BM_Verify)->VIGIL_SIZES;
BENCHMARK(BM_CompleteSolve)
    ->ArgNames({"agents", "steps"})
    ->Args({3, 40})
    ->Args({10, 100})
    ->Args({30, 300})
    ->Args({100, 1000})
    ->Args({1000, 1000})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace vigil::bench

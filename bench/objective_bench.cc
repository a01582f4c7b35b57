// One value + gradient evaluation of the information objective (joint
// fusion, sensor range 3 m, 1 m grid) across problem sizes, and with the map
// grown at a fixed team.  The counter s_per_agent_step must stay flat.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench_problems.h"
#include "vigil/information_objective.h"

namespace vigil::bench {
namespace {

void EvaluateObjective(benchmark::State& state, BenchProblem& p) {
  const ObjectiveTerm& objective = *p.scenario.problem.information();
  const Trajectory& q = p.reference;
  std::vector<double> gradient(q.data().size());
  EvaluateOptions options;
  options.num_threads = 1;
  // Untimed warm-up: the objective keeps its workspace between calls, so
  // the steady state (what a solve sees after its first evaluation) is
  // measured, not the first call's buffer allocation and page faults.
  objective.Evaluate(q, gradient.data(), options);
  for (auto _ : state) {
    std::fill(gradient.begin(), gradient.end(), 0.0);
    benchmark::DoNotOptimize(objective.Evaluate(q, gradient.data(), options));
    benchmark::ClobberMemory();
  }
  const double agent_steps = static_cast<double>(q.num_agents()) * q.horizon();
  state.counters["agent_steps"] = agent_steps;
  state.counters["locations"] =
      static_cast<double>(p.scenario.problem.information()->locations().size());
  // Seconds per agent-step (shown with an SI prefix, e.g. 750n = 750 ns).
  state.counters["s_per_agent_step"] = benchmark::Counter(
      agent_steps, benchmark::Counter::kIsIterationInvariantRate |
                       benchmark::Counter::kInvert);
}

void BM_ObjectiveGradient(benchmark::State& state) {
  EvaluateObjective(state, GetProblem(state.range(0), state.range(1), 1.0,
                                      /*constraints=*/false));
}
BENCHMARK(BM_ObjectiveGradient)
    ->ArgNames({"agents", "steps"})
    ->Args({3, 40})
    ->Args({10, 100})
    ->Args({30, 300})
    ->Args({100, 1000})
    ->Args({300, 1000})
    ->Args({1000, 1000})
    ->Unit(benchmark::kMillisecond);

// Map side x1, x2, x4 (area x1, x4, x16) at 30 agents x 300 steps.
void BM_ObjectiveMapGrowth(benchmark::State& state) {
  const double side = static_cast<double>(state.range(0));
  EvaluateObjective(state, GetProblem(30, 300, side * side, false));
  state.counters["map_side_factor"] = side;
}
BENCHMARK(BM_ObjectiveMapGrowth)
    ->ArgName("side")
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vigil::bench

// One value + gradient evaluation of the information objective (joint
// fusion, sensor range 3 m, 1 m grid) across problem sizes, and with the map
// grown at a fixed team.  The counter s_per_agent_step must stay flat.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench_problems.h"
#include "vigil/information_objective.h"
#include "vigil/scenario.h"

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

// What one solver step asks of the objective: value + gradient, then the
// curvature blocks at the same point.  Two trajectories alternate (the
// generated reference and the straight line), so that every iteration
// collects the events and runs the forward pass anew, as a new trial point
// does.
void EvaluateStep(benchmark::State& state, const ObjectiveTerm& objective,
                  const Trajectory& a, const Trajectory& b) {
  const size_t n = a.data().size();
  std::vector<double> gradient(n), blocks(n * a.dimension());
  EvaluateOptions options;
  options.num_threads = 1;
  bool first = true;
  for (auto _ : state) {
    const Trajectory& q = first ? a : b;
    first = !first;
    std::fill(gradient.begin(), gradient.end(), 0.0);
    std::fill(blocks.begin(), blocks.end(), 0.0);
    benchmark::DoNotOptimize(objective.Evaluate(q, gradient.data(), options));
    objective.AddCurvature(q, blocks.data(), options);
    benchmark::ClobberMemory();
  }
  state.counters["agent_steps"] =
      static_cast<double>(a.num_agents()) * a.horizon();
}

// The paper's map (scenarios/paper/test1.yaml: 3 agents x 40 steps, 11 x 11
// grid, no sensor range, per-agent fusion) at its straight-line start and at
// that start bent towards the map's centre.
void BM_PaperObjectiveStep(benchmark::State& state) {
  static const Scenario scenario = LoadScenario(std::string(VIGIL_SOURCE_DIR) +
                                                "/scenarios/paper/test1.yaml");
  const Problem& problem = scenario.problem;
  const Trajectory straight = problem.StraightLine();
  Trajectory bent = straight;
  for (int a = 0; a < bent.num_agents(); ++a) {
    for (int j = 0; j <= bent.horizon(); ++j) {
      const double w = 0.3 * j * (bent.horizon() - j) /
                       (0.25 * bent.horizon() * bent.horizon());
      for (int d = 0; d < bent.dimension(); ++d) {
        bent.at(a, j)[d] += w * (5.0 - bent.at(a, j)[d]);
      }
    }
  }
  EvaluateStep(state, *problem.information(), straight, bent);
}
BENCHMARK(BM_PaperObjectiveStep)->Unit(benchmark::kMicrosecond);

// The same step on the generated family (sensor range 3 m, joint fusion).
void BM_ObjectiveStep(benchmark::State& state) {
  BenchProblem& p = GetProblem(state.range(0), state.range(1), 1.0, false);
  EvaluateStep(state, *p.scenario.problem.information(), p.reference,
               p.straight);
}
BENCHMARK(BM_ObjectiveStep)
    ->ArgNames({"agents", "steps"})
    ->Args({3, 40})
    ->Args({30, 300})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vigil::bench

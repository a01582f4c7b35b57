// Writing a plan at scale: the text (PlanToJson) and the file (WritePlan:
// the text, then the atomic write with its fsync), positions only and with
// a solver state of the size a solve at that scale carries (about 4 rows
// per agent-step: z, u and the detector's window; the iterate and the best
// feasible one per variable).  The time limit holds only if this is small
// next to max(2 s, 5 % of the limit).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>

#include "vigil/plan.h"

namespace vigil::bench {
namespace {

Plan SyntheticPlan(int agents, int steps, bool with_state) {
  Plan plan;
  plan.scenario = "synthetic";
  plan.horizon = steps;
  plan.dimension = 2;
  plan.status = "TIME_LIMIT";
  plan.trajectory = Trajectory(agents, steps, 2);
  std::mt19937_64 random(2026);
  std::uniform_real_distribution<double> coordinate(0.0, 180.0);
  for (double& x : plan.trajectory.data()) x = coordinate(random);
  for (int a = 0; a < agents; ++a) {
    plan.agent_names.push_back("agent" + std::to_string(a));
  }
  if (!with_state) return plan;
  const size_t rows = 4 * static_cast<size_t>(agents) * steps;
  const size_t variables = plan.trajectory.data().size();
  std::normal_distribution<double> dual(0.0, 1e-3);
  SolverState& state = plan.state;
  state.layout.push_back({"all", static_cast<int>(rows), -1, {}});
  state.z.resize(rows);
  state.u.resize(rows);
  for (size_t i = 0; i < rows; ++i) {
    state.z[i] = coordinate(random);
    state.u[i] = dual(random);
  }
  state.rho.assign(1, 0.5);
  state.carry["iterate"] = plan.trajectory.data();
  state.carry["window"] = state.u;
  state.carry["best"].assign(variables, 0.25);
  return plan;
}

void Counters(benchmark::State& state, const std::string& text) {
  state.counters["bytes"] = static_cast<double>(text.size());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(text.size()));
}

void BM_PlanToJson(benchmark::State& state) {
  const Plan plan =
      SyntheticPlan(state.range(0), state.range(1), state.range(2) != 0);
  std::string text;
  for (auto _ : state) {
    text = PlanToJson(plan);
    benchmark::DoNotOptimize(text.data());
  }
  Counters(state, text);
}

void BM_WritePlan(benchmark::State& state) {
  const Plan plan =
      SyntheticPlan(state.range(0), state.range(1), state.range(2) != 0);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("vigil_plan_write_bench." + std::to_string(::getpid()) + ".json");
  for (auto _ : state) WritePlan(plan, path);
  Counters(state, PlanToJson(plan));
  std::filesystem::remove(path);
}

void PlanSizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"agents", "steps", "state"})
      ->Args({3, 40, 1})
      ->Args({300, 1000, 0})
      ->Args({300, 1000, 1})
      ->Args({1000, 1000, 0})
      ->Args({1000, 1000, 1})
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}
BENCHMARK(BM_PlanToJson)->Apply(PlanSizes);
BENCHMARK(BM_WritePlan)->Apply(PlanSizes);

}  // namespace
}  // namespace vigil::bench

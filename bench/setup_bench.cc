// Set-up and bookkeeping that must stay linear in the problem's size:
// building a problem with many named constraints, and solving many trivial
// agents (every per-agent and per-constraint cost of a solve, with almost
// no optimisation to do).
#include <benchmark/benchmark.h>

#include <string>

#include "vigil/problem.h"
#include "vigil/solver.h"

namespace vigil::bench {
namespace {

std::string Numbered(const char* prefix, int i) {
  std::string name = prefix;
  name += std::to_string(i);
  return name;
}

// agents on a row, each moving 1 m in +y over the horizon.
Problem RowOfAgents(int agents, int horizon) {
  Problem problem(2, horizon, 1.0);
  for (int a = 0; a < agents; ++a) {
    Agent agent;
    agent.name = Numbered("r", a);
    agent.start = Eigen::Vector2d(a, 0.0);
    agent.goal = Eigen::VectorXd(Eigen::Vector2d(a, 1.0));
    problem.AddAgent(agent);
  }
  return problem;
}

// range(0) named meetings between neighbours of 200 agents: each name is
// checked against all earlier ones, by hash.
void BM_BuildNamedMeetings(benchmark::State& state) {
  const int meetings = static_cast<int>(state.range(0));
  constexpr int kAgents = 200;
  for (auto _ : state) {
    Problem problem = RowOfAgents(kAgents, 100);
    for (int m = 0; m < meetings; ++m) {
      const int a = m % (kAgents - 1);
      const int step = 1 + m % 99;
      problem.AddMeeting(Numbered("meet/", m), a, a + 1, {step, step}, 2.0);
    }
    benchmark::DoNotOptimize(problem.num_constraints());
  }
  state.counters["constraints"] = meetings + kAgents;
  state.SetComplexityN(meetings);
}

// A complete solve of range(0) agents x 10 steps whose straight lines are
// feasible: the solve's cost is its bookkeeping.
void BM_SolveTrivialAgents(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  Problem problem = RowOfAgents(agents, 10);
  SolverSummary summary;
  for (auto _ : state) {
    Trajectory q = problem.StraightLine();
    Solve(SolverOptions(), &problem, &q, &summary);
  }
  state.SetLabel(ToString(summary.status));
  state.counters["iterations"] = summary.iterations;
  state.counters["timed_fraction"] =
      summary.TimedSeconds() / summary.total_seconds;
  state.counters["finish_s"] = summary.finish_seconds;
  state.counters["setup_s"] = summary.setup_seconds;
  state.SetComplexityN(agents);
}

BENCHMARK(BM_BuildNamedMeetings)
    ->ArgName("meetings")
    ->RangeMultiplier(4)
    ->Range(1250, 20000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();
BENCHMARK(BM_SolveTrivialAgents)
    ->ArgName("agents")
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(30000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Complexity();

}  // namespace
}  // namespace vigil::bench

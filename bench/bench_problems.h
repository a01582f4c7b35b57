// Shared set-up of the benchmarks: generated scenarios, cached per size.
#ifndef VIGIL_BENCH_BENCH_PROBLEMS_H_
#define VIGIL_BENCH_BENCH_PROBLEMS_H_

#include <map>
#include <memory>
#include <tuple>

#include "vigil/generator.h"
#include "vigil/scenario.h"

namespace vigil::bench {

struct BenchProblem {
  Scenario scenario;
  Trajectory reference;  // feasible by construction
  Trajectory straight;   // the straight-line start
};

// The generated scenario family of issue "scale and speed" at one size;
// area_scale multiplies the map's area (4 = side doubled).  Cached, since
// Google Benchmark calls a benchmark function several times.
inline BenchProblem& GetProblem(int agents, int steps, double area_scale = 1.0,
                                bool constraints = true) {
  using Key = std::tuple<int, int, double, bool>;
  static std::map<Key, std::unique_ptr<BenchProblem>> cache;
  auto& slot = cache[Key{agents, steps, area_scale, constraints}];
  if (!slot) {
    GeneratorOptions o;
    o.agents = agents;
    o.steps = steps;
    o.seed = 2026;
    o.area_per_agent *= area_scale;
    o.zones = o.meetings = o.waypoints = constraints;
    GeneratedScenario g = GenerateScenario(o);
    Scenario s = ParseScenario(g.yaml, "generated.yaml");
    Trajectory straight = s.problem.StraightLine();
    slot.reset(new BenchProblem{std::move(s), std::move(g.reference),
                                std::move(straight)});
  }
  return *slot;
}

}  // namespace vigil::bench

#endif  // VIGIL_BENCH_BENCH_PROBLEMS_H_

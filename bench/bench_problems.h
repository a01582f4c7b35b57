// Shared set-up of the benchmarks: generated scenarios, cached per size.
#ifndef VIGIL_BENCH_BENCH_PROBLEMS_H_
#define VIGIL_BENCH_BENCH_PROBLEMS_H_

#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "solver/normal_matrix.h"
#include "solver/stacked_jacobian.h"
#include "solver/structure_builder.h"
#include "solver/variable_layout.h"
#include "vigil/generator.h"
#include "vigil/scenario.h"

namespace vigil::bench {

struct BenchProblem {
  Scenario scenario;
  Trajectory reference;  // feasible by construction
  Trajectory straight;   // the straight-line start
};

// The generated scenario family of the scale benchmarks at one size;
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

// The solver's stacked Jacobian and normal matrix of a generated problem
// (its functions as the solver stacks them), at its straight-line start
// (separation and similar terms updated first).
struct Assembled {
  explicit Assembled(BenchProblem& p)
      : problem(p.scenario.problem),
        layout(problem),
        jacobian(Functions(&problem, p.straight), layout, 1),
        normal(jacobian, layout) {
    jacobian.Evaluate(p.straight, true, &values);
    weights.assign(jacobian.num_terms(), 1.0);
    curvature.assign(p.straight.data().size() * problem.dimension(), 0.0);
  }
  static std::vector<const StencilFunction*> Functions(Problem* problem,
                                                       const Trajectory& q) {
    internal::UpdateConstraintTerms(problem, q);
    return internal::StackedFunctions(*problem);
  }
  void Assemble() {
    normal.Assemble(jacobian, values, weights, curvature.data(), layout);
    normal.SetDamping(1e-4, 1e-9, 0.0);
  }

  Problem& problem;
  internal::VariableLayout layout;
  internal::StackedJacobian jacobian;
  internal::NormalMatrix normal;
  internal::StackedValues values;
  std::vector<double> weights, curvature;
};

}  // namespace vigil::bench

#endif  // VIGIL_BENCH_BENCH_PROBLEMS_H_

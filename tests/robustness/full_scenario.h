// A scenario that uses every field of the format, for tests that damage
// each field in turn.
#ifndef VIGIL_TESTS_ROBUSTNESS_FULL_SCENARIO_H_
#define VIGIL_TESTS_ROBUSTNESS_FULL_SCENARIO_H_

namespace vigil::testing {

// Every field of the format (docs/scenario-format.md) at least once.
inline constexpr char kFullScenario[] = R"(format: vigil-scenario/1
name: full
description: every field
dimension: 2
horizon: 20
dt: 0.5
max_step: 1.0
agents:
  - {name: a, start: [0, 0], goal: [8, 8], max_step: 1.2}
  - {name: b, start: [8, 0], goal: [0, 8]}
map:
  grid: {min: [0, 0], max: [8, 8], spacing: 2.0}
  sigma: 1.5
  gain: 1.0
  process_noise: 0.01
  fusion: joint
  softmin_temperature: 1.0
  sensor_range: 3.0
  measure_start: false
  measure_goal: false
  weight: 1.0
obstacles:
  - {name: box, box: {min: [3, 5], max: [5, 6]}, margin: 0.1, segments: true}
  - {name: tri, polygon: [[6, 2], [7, 2], [6.5, 3]], protected: true}
  - {name: half, halfspaces: [{normal: [1, 0], offset: 2.5}, {normal: [-1, 0], offset: -2}, {normal: [0, 1], offset: 2}, {normal: [0, -1], offset: -1}]}
waypoints:
  - {name: w, point: [1, 6], radius: 0.3, window: [0, 20], agent: a}
meetings:
  - {name: m, agents: [a, b], window: [8, 12], distance: 0.2}
bounds: {min: [-1, -1], max: [9, 9]}
separation: 0.1
observation: {distance: 1.0, checkpoints: [start, goal]}
solver:
  max_iterations: 50
  time_limit_seconds: 60
  initial_rho: 0.1
  polish: true
  num_threads: 1
)";

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_ROBUSTNESS_FULL_SCENARIO_H_

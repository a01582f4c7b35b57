# four agents crossing at the centre, separated
format: vigil-scenario/1
name: crossing-2d
dimension: 2
horizon: 30
max_step: 0.6
agents:
  - {name: n, start: [5, 9], goal: [5, 1]}
  - {name: s, start: [5, 1], goal: [5, 9]}
  - {name: e, start: [9, 5], goal: [1, 5]}
  - {name: w, start: [1, 5], goal: [9, 5]}
map:
  grid: {min: [0, 0], max: [10, 10], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
bounds: {min: [0, 0], max: [10, 10]}
separation: 0.8

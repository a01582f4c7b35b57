# four agents crossing at the centre, separated
format: vigil-scenario/1
name: crossing-3d
dimension: 3
horizon: 30
max_step: 0.6
agents:
  - {name: n, start: [4, 7, 1.5], goal: [4, 1, 1.5]}
  - {name: s, start: [4, 1, 1.5], goal: [4, 7, 1.5]}
  - {name: e, start: [7, 4, 1.5], goal: [1, 4, 1.5]}
  - {name: w, start: [1, 4, 1.5], goal: [7, 4, 1.5]}
map:
  grid: {min: [0, 0, 0], max: [8, 8, 3], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
bounds: {min: [0, 0, 0], max: [8, 8, 3]}
separation: 0.8

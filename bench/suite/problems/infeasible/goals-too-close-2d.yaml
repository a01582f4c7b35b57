# goals closer than the separation
format: vigil-scenario/1
name: goals-too-close-2d
dimension: 2
horizon: 20
max_step: 0.6
agents:
  - {name: r1, start: [1, 1], goal: [5, 5]}
  - {name: r2, start: [7, 1], goal: [5.2, 5]}
map:
  grid: {min: [0, 0], max: [10, 10], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
separation: 0.5

# start-goal distance 1 cm under the travel budget
format: vigil-scenario/1
name: near-travel-2d
dimension: 2
horizon: 18
max_step: 0.5
agents:
  - {name: r1, start: [0.5, 5], goal: [9.49, 5]}
map:
  grid: {min: [0, 0], max: [10, 10], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
bounds: {min: [0, 0], max: [10, 10]}

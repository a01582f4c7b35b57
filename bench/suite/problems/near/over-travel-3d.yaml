# start-goal distance -1 cm under the travel budget (infeasible by 1 cm)
format: vigil-scenario/1
name: over-travel-3d
dimension: 3
horizon: 18
max_step: 0.5
agents:
  - {name: r1, start: [0.5, 4, 1.5], goal: [9.51, 4, 1.5]}
map:
  grid: {min: [0, 0, 0], max: [8, 8, 3], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
bounds: {min: [0, 0, 0], max: [10, 8, 3]}

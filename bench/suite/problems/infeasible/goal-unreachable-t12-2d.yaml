# the goal is beyond the travel budget
format: vigil-scenario/1
name: goal-unreachable-t12-2d
dimension: 2
horizon: 12
max_step: 0.5
agents:
  - {name: r1, start: [0.5, 2], goal: [9.5, 2]}
  - {name: r2, start: [0.5, 6], goal: [2, 6]}
map:
  grid: {min: [0, 0], max: [10, 10], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3

# the goal is beyond the travel budget
format: vigil-scenario/1
name: goal-unreachable-t8-3d
dimension: 3
horizon: 8
max_step: 0.5
agents:
  - {name: r1, start: [0.5, 2, 1.5], goal: [7.5, 2, 1.5]}
  - {name: r2, start: [0.5, 6, 1.5], goal: [2, 6, 1.5]}
map:
  grid: {min: [0, 0, 0], max: [8, 8, 3], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3

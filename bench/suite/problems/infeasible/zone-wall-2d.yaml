# a zone across the keep-in box between start and goal
format: vigil-scenario/1
name: zone-wall-2d
dimension: 2
horizon: 30
max_step: 0.6
agents:
  - {name: r1, start: [1, 2], goal: [9, 2]}
  - {name: r2, start: [1, 7], goal: [3, 7]}
map:
  grid: {min: [0, 0], max: [10, 10], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
obstacles:
  - {name: wall, box: {min: [4.5, -1], max: [5.5, 11]}}
bounds: {min: [0, 0], max: [10, 10]}

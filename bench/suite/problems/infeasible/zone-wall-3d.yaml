# a zone across the keep-in box between start and goal
format: vigil-scenario/1
name: zone-wall-3d
dimension: 3
horizon: 30
max_step: 0.6
agents:
  - {name: r1, start: [1, 2, 1.5], goal: [7, 2, 1.5]}
  - {name: r2, start: [1, 7, 1.5], goal: [3, 7, 1.5]}
map:
  grid: {min: [0, 0, 0], max: [8, 8, 3], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
obstacles:
  - {name: wall, box: {min: [3.5, -1, -1], max: [4.5, 9, 4]}}
bounds: {min: [0, 0, 0], max: [8, 8, 3]}

# a box in the way of every agent
format: vigil-scenario/1
name: zone-box-3d
dimension: 3
horizon: 30
max_step: 0.6
agents:
  - {name: r1, start: [0.5, 0.5, 1.5], goal: [7.5, 7.5, 1.5]}
  - {name: r2, start: [7.5, 0.5, 1.5], goal: [0.5, 7.5, 1.5]}
  - {name: r3, start: [4, 0.5, 1.5], goal: [4, 7.5, 1.5]}
map:
  grid: {min: [0, 0, 0], max: [8, 8, 3], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
obstacles:
  - {name: block, box: {min: [2.5, 2.5, -1], max: [5.5, 5.5, 4]}}

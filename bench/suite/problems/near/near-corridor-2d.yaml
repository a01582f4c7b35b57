# a gap 1 cm wider than the zones' margins
format: vigil-scenario/1
name: near-corridor-2d
dimension: 2
horizon: 30
max_step: 0.5
agents:
  - {name: r1, start: [1, 5], goal: [9, 5]}
map:
  grid: {min: [0, 0], max: [10, 10], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
obstacles:
  - {name: south, box: {min: [4.5, -1], max: [5.5, 4.8]}, margin: 0.195}
  - {name: north, box: {min: [4.5, 5.2], max: [5.5, 11]}, margin: 0.195}
bounds: {min: [0, 0], max: [10, 10]}

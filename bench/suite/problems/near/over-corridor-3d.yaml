# a gap -1 cm wider than the zones' margins (infeasible by 1 cm)
format: vigil-scenario/1
name: over-corridor-3d
dimension: 3
horizon: 30
max_step: 0.5
agents:
  - {name: r1, start: [1, 5, 1.5], goal: [9, 5, 1.5]}
map:
  grid: {min: [0, 0, 0], max: [8, 8, 3], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
obstacles:
  - {name: south, box: {min: [4.5, -1, -1], max: [5.5, 4.8, 4]}, margin: 0.205}
  - {name: north, box: {min: [4.5, 5.2, -1], max: [5.5, 11, 4]}, margin: 0.205}
bounds: {min: [0, 0, 0], max: [10, 10, 3]}

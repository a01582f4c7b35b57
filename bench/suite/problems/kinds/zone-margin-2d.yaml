# a zone with a margin
format: vigil-scenario/1
name: zone-margin-2d
dimension: 2
horizon: 30
max_step: 0.6
agents:
  - {name: r1, start: [0.5, 0.5], goal: [9.5, 9.5]}
  - {name: r2, start: [9.5, 0.5], goal: [0.5, 9.5]}
  - {name: r3, start: [5, 0.5], goal: [5, 9.5]}
map:
  grid: {min: [0, 0], max: [10, 10], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
obstacles:
  - {name: pad, box: {min: [4, 4], max: [6, 6]}, margin: 0.3}

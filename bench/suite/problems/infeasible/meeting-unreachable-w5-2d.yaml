# a meeting out of reach in its window
format: vigil-scenario/1
name: meeting-unreachable-w5-2d
dimension: 2
horizon: 30
max_step: 0.5
agents:
  - {name: r1, start: [0.5, 4], goal: [0.5, 5]}
  - {name: r2, start: [9.5, 4], goal: [9.5, 5]}
map:
  grid: {min: [0, 0], max: [10, 10], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
meetings:
  - {name: mfar, agents: [r1, r2], window: [0, 4], distance: 0.5}

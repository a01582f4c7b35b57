# a meeting out of reach in its window
format: vigil-scenario/1
name: meeting-unreachable-w1-3d
dimension: 3
horizon: 30
max_step: 0.5
agents:
  - {name: r1, start: [0.5, 4, 1.5], goal: [0.5, 5, 1.5]}
  - {name: r2, start: [7.5, 4, 1.5], goal: [7.5, 5, 1.5]}
map:
  grid: {min: [0, 0, 0], max: [8, 8, 3], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
meetings:
  - {name: mfar, agents: [r1, r2], window: [4, 4], distance: 0.5}

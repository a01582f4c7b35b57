# meeting distance 1 cm above the separation
format: vigil-scenario/1
name: near-separated-meeting-3d
dimension: 3
horizon: 30
max_step: 0.5
agents:
  - {name: r1, start: [1, 4, 1.5], goal: [1, 4, 1.5]}
  - {name: r2, start: [7, 4, 1.5], goal: [7, 4, 1.5]}
map:
  grid: {min: [0, 0, 0], max: [8, 8, 3], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
meetings:
  - {name: close, agents: [r1, r2], window: [12, 12], distance: 0.5}
separation: 0.49

# meeting distance -1 cm above the separation (infeasible by 1 cm)
format: vigil-scenario/1
name: over-separated-meeting-2d
dimension: 2
horizon: 30
max_step: 0.5
agents:
  - {name: r1, start: [1, 4], goal: [1, 4]}
  - {name: r2, start: [7, 4], goal: [7, 4]}
map:
  grid: {min: [0, 0], max: [10, 10], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
meetings:
  - {name: close, agents: [r1, r2], window: [12, 12], distance: 0.5}
separation: 0.51

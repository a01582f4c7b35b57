# one meeting
format: vigil-scenario/1
name: meeting-2d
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
meetings:
  - {name: m12, agents: [r1, r2], window: [12, 18], distance: 0.3}

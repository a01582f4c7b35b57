# a one-step meeting 1 cm inside reach
format: vigil-scenario/1
name: near-meeting-2d
dimension: 2
horizon: 30
max_step: 0.5
agents:
  - {name: r1, start: [0, 4], goal: [0, 4]}
  - {name: r2, start: [8, 4], goal: [8, 4]}
map:
  grid: {min: [0, 0], max: [10, 10], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
meetings:
  - {name: rendezvous, agents: [r1, r2], window: [7, 7], distance: 1.01}

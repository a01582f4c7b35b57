# a one-step meeting -1 cm inside reach (infeasible by 1 cm)
format: vigil-scenario/1
name: over-meeting-3d
dimension: 3
horizon: 30
max_step: 0.5
agents:
  - {name: r1, start: [0, 4, 1.5], goal: [0, 4, 1.5]}
  - {name: r2, start: [8, 4, 1.5], goal: [8, 4, 1.5]}
map:
  grid: {min: [0, 0, 0], max: [8, 8, 3], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
meetings:
  - {name: rendezvous, agents: [r1, r2], window: [7, 7], distance: 0.99}

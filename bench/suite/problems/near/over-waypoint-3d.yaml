# a one-step waypoint -1 cm inside reach (infeasible by 1 cm)
format: vigil-scenario/1
name: over-waypoint-3d
dimension: 3
horizon: 30
max_step: 0.5
agents:
  - {name: r1, start: [1, 1, 1.5], goal: [1, 1, 1.5]}
  - {name: r2, start: [1, 6, 1.5], goal: [7, 6, 1.5]}
map:
  grid: {min: [0, 0, 0], max: [8, 8, 3], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
waypoints:
  - {name: reach, point: [6.51, 1, 1.5], radius: 0.5, agent: r1, window: [10, 10]}

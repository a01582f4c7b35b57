# a one-step waypoint 1 cm inside reach
format: vigil-scenario/1
name: near-waypoint-2d
dimension: 2
horizon: 30
max_step: 0.5
agents:
  - {name: r1, start: [1, 1], goal: [1, 1]}
  - {name: r2, start: [1, 6], goal: [7, 6]}
map:
  grid: {min: [0, 0], max: [10, 10], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
waypoints:
  - {name: reach, point: [6.49, 1], radius: 0.5, agent: r1, window: [10, 10]}

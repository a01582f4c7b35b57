# two free ends, a waypoint and a meeting
format: vigil-scenario/1
name: free-ends-2d
dimension: 2
horizon: 30
max_step: 0.6
agents:
  - {name: r1, start: [0.5, 0.5], goal: [9.5, 9.5]}
  - {name: r2, start: [9.5, 0.5]}
  - {name: r3, start: [5, 0.5]}
map:
  grid: {min: [0, 0], max: [10, 10], spacing: 1}
  sigma: 1
  fusion: joint
  sensor_range: 3
waypoints:
  - {name: w2, point: [9, 9], radius: 0.3, agent: r2, window: [15, 25]}
meetings:
  - {name: m13, agents: [r1, r3], window: [20, 26], distance: 0.4}
separation: 0.3

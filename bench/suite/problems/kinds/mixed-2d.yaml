# every kind at once
format: vigil-scenario/1
name: mixed-2d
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
obstacles:
  - {name: west, box: {min: [1.5, 4.5], max: [3, 6]}}
  - {name: east, box: {min: [7, 4], max: [8.5, 5.5]}}
waypoints:
  - {name: w1, point: [5, 5], radius: 0.3, window: [10, 20], agent: r3}
meetings:
  - {name: m12, agents: [r1, r2], window: [12, 18], distance: 0.3}
  - {name: m23, agents: [r2, r3], window: [20, 25], distance: 0.5}
bounds: {min: [0, 0], max: [10, 10]}
separation: 0.25

# Three-dimensional example: two drones cross a hall over a tall pillar and
# under a beam, keep 0.5 m apart and meet mid-air.
format: vigil-scenario/1
name: drones-3d
dimension: 3
horizon: 30
dt: 0.5
max_step: 0.6
agents:
  - {name: d1, start: [0, 0, 1], goal: [8, 8, 2]}
  - {name: d2, start: [8, 0, 1], goal: [0, 8, 2]}
map:
  grid: {min: [0, 0, 0], max: [8, 8, 3], spacing: 2.0}
  sigma: 1.5
  fusion: joint
  sensor_range: 4.0
obstacles:
  - {name: pillar, box: {min: [3.5, 3.5, 0], max: [4.5, 4.5, 3]}, margin: 0.2}
  - name: beam
    halfspaces:
      - {normal: [0, 1, 0], offset: 6.5}
      - {normal: [0, -1, 0], offset: -6}
      - {normal: [0, 0, -1], offset: -2.5}
      - {normal: [0, 0, 1], offset: 3}
meetings:
  - {name: handshake, agents: [d1, d2], window: [12, 18], distance: 0.6}
bounds: {min: [0, 0, 0], max: [8, 8, 3]}
separation: 0.5

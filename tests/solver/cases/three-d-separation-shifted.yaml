# three-d-separation moved by (100, -50, 20): the same cube, slab, waypoint,
# meeting and separation, away from the origin.
format: vigil-scenario/1
name: qa-3d
dimension: 3
horizon: 25
dt: 0.2
max_step: 0.5
agents:
- name: u1
  start: [100, -50, 21]
  goal: [108, -44, 21]
- name: u2
  start: [108, -50, 22]
  goal: [100, -44, 22]
obstacles:
- name: cube
  margin: 0.1
  halfspaces:
  - normal: [1.0, 0.0, 0.0]
    offset: 105.0
  - normal: [-1.0, 0.0, 0.0]
    offset: -103.0
  - normal: [0.0, 1.0, 0.0]
    offset: -46.0
  - normal: [0.0, -1.0, 0.0]
    offset: 48.0
  - normal: [0.0, 0.0, 1.0]
    offset: 23.0
  - normal: [0.0, 0.0, -1.0]
    offset: -20.0
- name: slab
  halfspaces:
  - normal: [0.0, 0.0, 1.0]
    offset: 20.5
  - normal: [0.0, 0.0, -1.0]
    offset: -20.0
  - normal: [0.7071067811865475, 0.7071067811865475, 0.0]
    offset: 49.497474683058314
  margin: 0.05
waypoints:
- name: high
  point: [104, -45, 22.5]
  radius: 0.2
  window: [8, 18]
  agent: u1
meetings:
- name: rv
  agents: [u1, u2]
  window: [5, 20]
  distance: 0.8
bounds:
  min: [99, -51, 20]
  max: [109, -43, 23]
separation: 0.4
map:
  grid:
    min: [100, -50, 20]
    max: [108, -44, 23]
    spacing: 1.0
  sigma: 1.0
  sensor_range: 3.0
  fusion: joint

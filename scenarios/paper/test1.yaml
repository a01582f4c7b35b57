# Paper section VII-A, baseline test (Fig. 1a): travel bounds and the map
# edge only, straight-line start.  Published: information min 1.8, max 5.5.
format: vigil-scenario/1
name: paper-test1
description: >-
  Three agents map a 10 m x 10 m field; only the travel bound per step and
  the keep-in box constrain them.
dimension: 2
horizon: 40
dt: 1.0
max_step: 0.5
agents:
  - {name: r1, start: [0, 0], goal: [10, 10]}
  - {name: r2, start: [10, 0], goal: [4, 5]}
  - {name: r3, start: [5, 0], goal: [5, 10]}
map:
  grid: {min: [0, 0], max: [10, 10], spacing: 1.0}
  sigma: 1.0
  gain: 1.0
  process_noise: 0.01
  fusion: per_agent          # the authors' toolbox: one filter per agent
  softmin_temperature: 1.0
bounds: {min: [0, 0], max: [10, 10]}
# The paper's experiments with the paper's method; the default method (the
# augmented Lagrangian) gives the chain docs/algorithm.md quotes.
solver: {method: admm}

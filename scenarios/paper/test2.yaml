# Paper section VII-A, second test (Fig. 1b): two forbidden zones and an
# introspection meeting of r1 and r2, started from test 1's plan.
# Published: information min 1.4, max 7.2.
format: vigil-scenario/1
name: paper-test2
description: >-
  The baseline plus two forbidden boxes and a meeting of r1 and r2 (within
  0.1 m) between steps 22 and 28.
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
  fusion: per_agent
  softmin_temperature: 1.0
bounds: {min: [0, 0], max: [10, 10]}
obstacles:
  - {name: zone1, box: {min: [6, -1], max: [8, 4]}}
  - {name: zone2, box: {min: [0.5, 6], max: [2, 7.5]}}
meetings:
  - {name: m12, agents: [r1, r2], window: [22, 28], distance: 0.1}
# Written by solving test1.yaml; `vigil solve --initial PLAN` overrides it.
initial: {plan: test1.plan.json}
# The paper's experiments with the paper's method; the default method (the
# augmented Lagrangian) gives the chain docs/algorithm.md quotes.
solver: {method: admm}

# Paper section VII-A, third test (Fig. 1c): test 2 plus a waypoint at
# (7, 7) for any agent at any time and a meeting of r1 and r3, started from
# test 2's plan.  Published: information min 1.3, max 10.0.
format: vigil-scenario/1
name: paper-test3
description: >-
  Test 2 plus a visit of (7, 7) within 0.1 m by any agent during the whole
  mission and a meeting of r1 and r3 between steps 33 and 37.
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
waypoints:
  # The paper gives no radius; 0.1 m matches the meetings' distance.
  - {name: w1, point: [7, 7], radius: 0.1, window: [0, 40]}
meetings:
  - {name: m12, agents: [r1, r2], window: [22, 28], distance: 0.1}
  - {name: m13, agents: [r1, r3], window: [33, 37], distance: 0.1}
# Written by solving test2.yaml; `vigil solve --initial PLAN` overrides it.
initial: {plan: test2.plan.json}
# The paper's experiments with the paper's method; the default method (the
# augmented Lagrangian) gives the chain docs/algorithm.md quotes.
solver: {method: admm}

# A courier passes a protected vault escorted by a guard on a parallel lane
# 1.6 m away, beyond the observation distance (1 m).  They meet at fixed
# steps 6 and 14, so each agent is observed at steps 0, 6, 14 and 20; the
# gaps in between are scheduled.  `observation.enforce` adds a reach-set
# constraint for each of them: the solver keeps every unobserved reach set
# clear of the vault, so the plan is secure by construction (docs/security.md).
format: vigil-scenario/1
name: escort
description: courier and guard with fixed meetings, secure by construction
dimension: 2
horizon: 20
max_step: 1.0
agents:
  - {name: courier, start: [0, 0], goal: [10, 0]}
  - {name: guard, start: [0, 1.6], goal: [10, 1.6]}
obstacles:
  - {name: vault, box: {min: [4, -3], max: [6, -2]}, protected: true}
meetings:
  - {name: handover, agents: [courier, guard], window: [6, 6], distance: 0.8}
  - {name: check, agents: [courier, guard], window: [14, 14], distance: 0.8}
bounds: {min: [-1, -4], max: [11, 3]}
observation:
  distance: 1.0
  checkpoints: [start, goal]
  enforce: {margin: 0.05}

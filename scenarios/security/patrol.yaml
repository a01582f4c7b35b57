# A courier passes a protected vault; a guard walks a parallel lane 1.6 m
# away, out of observation range (1 m).  Without meetings each agent is seen
# only at its start and goal, and in between either could detour into the
# vault: `vigil audit` says insecure.  `vigil solve --secure` adds meetings
# of the two until no unobserved gap can reach the vault (docs/security.md).
format: vigil-scenario/1
name: patrol
description: courier and guard past a protected vault
dimension: 2
horizon: 20
max_step: 1.0
agents:
  - {name: courier, start: [0, 0], goal: [10, 0]}
  - {name: guard, start: [0, 1.6], goal: [10, 1.6]}
obstacles:
  - {name: vault, box: {min: [4, -3], max: [6, -2]}, protected: true}
bounds: {min: [-1, -4], max: [11, 3]}
observation: {distance: 1.0, checkpoints: [start, goal]}

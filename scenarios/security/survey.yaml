# The patrol layout (courier and guard 1.6 m apart past a protected vault)
# with a survey objective: both agents also spread out to observe a 1 m grid
# (information map), which pulls their paths apart and towards the vault.
# Re-solves move the paths, so gaps that were secure can become insecure
# again: `--secure-method meetings` does not lock them (with `--method
# admm` its seventh solve does not converge), `both` locks the gaps it has
# made secure with reach-set constraints and succeeds (docs/security.md).
format: vigil-scenario/1
name: survey
description: courier and guard surveying past a protected vault
dimension: 2
horizon: 20
max_step: 1.0
agents:
  - {name: courier, start: [0, 0], goal: [10, 0]}
  - {name: guard, start: [0, 1.6], goal: [10, 1.6]}
map:
  grid: {min: [0, -3], max: [10, 3], spacing: 1.0}
  sigma: 1.0
  fusion: joint
obstacles:
  - {name: vault, box: {min: [4, -3], max: [6, -2]}, protected: true}
bounds: {min: [-1, -4], max: [11, 3]}
observation: {distance: 1.0, checkpoints: [start, goal]}

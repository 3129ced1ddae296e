# scenarios/grid.yaml (the same 20 locations no tuning used, draws, camera
# and cell) planned by the task-space planner, so that `spatula compare`
# pairs the two planners trial by trial over the whole grill (README,
# "Planners by name"). No expectations: it is the baseline the collocation
# planner is compared with, not a gate.
name: grid_task_space
description: "grid.yaml planned by the task-space planner (blade curves in SE(3), then IK)."
behavior: flip
trials: 3
seed: 11
locations:
  - [0.58, -0.52, 0.072]
  - [0.58, -0.33, 0.072]
  - [0.58, -0.14, 0.072]
  - [0.58, +0.05, 0.072]
  - [0.58, +0.22, 0.072]
  - [0.69, -0.52, 0.072]
  - [0.69, -0.33, 0.072]
  - [0.69, -0.14, 0.072]
  - [0.69, +0.05, 0.072]
  - [0.69, +0.22, 0.072]
  - [0.80, -0.52, 0.072]
  - [0.80, -0.33, 0.072]
  - [0.80, -0.14, 0.072]
  - [0.80, +0.05, 0.072]
  - [0.80, +0.22, 0.072]
  - [0.91, -0.52, 0.072]
  - [0.91, -0.33, 0.072]
  - [0.91, -0.14, 0.072]
  - [0.91, +0.05, 0.072]
  - [0.91, +0.22, 0.072]
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  grill_friction: [0.7, 0.9]
  burger_mass_kg: [0.09, 0.13]
  burger_diameter_m: [0.095, 0.105]
vision: true
realism: paper
planner:
  kind: task_space

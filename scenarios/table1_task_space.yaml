# The paper's Table I (scenarios/table1.yaml: the same locations, draws,
# camera and cell) planned by the task-space planner, the method the paper's
# Section I sets out from: an optimal blade curve in SE(3) per sub-behaviour,
# then inverse kinematics at the servo rate, then the joint limits checked
# (README, "Planners by name"). Its trials record why a plan failed: the
# sub-behaviour, the sample, the joint and the limit. No expectations: it is
# the baseline the collocation planner is compared with, not a gate.
name: table1_task_space
description: "Table I of the paper planned by the task-space planner (blade curves in SE(3), then IK)."
behavior: flip
trials: 10
seed: 1
locations:
  - [0.64, -0.33, 0.073]
  - [0.75,  0.00, 0.073]
  - [0.76,  0.09, 0.072]
  - [0.64, -0.33, 0.072]
  - [0.68, -0.31, 0.072]
  - [0.69, -0.16, 0.072]
  - [0.73, -0.13, 0.072]
  - [0.73, -0.18, 0.072]
  - [0.75, -0.45, 0.072]
  - [0.84,  0.12, 0.072]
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

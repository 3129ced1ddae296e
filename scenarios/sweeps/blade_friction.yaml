# How success falls when the blade is greasier or stickier than the robot
# is told: Table I's locations in the paper's realism, the true blade
# friction fixed at 0.15 to 0.6 while the robot is told 0.35 (Table I's).
# spatula sweep scenarios/sweeps/blade_friction.yaml --out runs/blade_friction
name: blade_friction
description: "Flip success against the blade's true friction, 0.15-0.6, the robot told 0.35, common random numbers."
behavior: flip
trials: 10
seed: 11
locations:
  - [0.73, -0.18, 0.072]
  - [0.75,  0.00, 0.072]
  - [0.64, -0.33, 0.072]
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  grill_friction: [0.7, 0.9]
  burger_mass_kg: [0.09, 0.13]
  burger_diameter_m: [0.095, 0.105]
realism: paper
belief:
  blade_friction: 0.35
sweep:
  vary:
    perturb.blade_friction: [0.15, 0.25, 0.35, 0.45, 0.6]

# How success falls with the patty's thickness: Table I's locations in the
# paper's realism, the thickness fixed at 8 to 25 mm while the robot is told
# the model's (15 mm).
# spatula sweep scenarios/sweeps/patty_thickness.yaml --out runs/patty_thickness
name: patty_thickness
description: "Flip success against the patty's thickness, 8-25 mm, the robot told the model's, common random numbers."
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
sweep:
  vary:
    realism.burger_thickness_m: [0.008, 0.012, 0.015, 0.02, 0.025]

# How success falls with the patty's mass: Table I's locations in the
# paper's realism, the true mass fixed at 0.06 to 0.2 kg while the robot is
# told the model's (0.11 kg).
# spatula sweep scenarios/sweeps/patty_mass.yaml --out runs/patty_mass
name: patty_mass
description: "Flip success against the patty's true mass, 0.06-0.2 kg, the robot told the model's, common random numbers."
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
    perturb.burger_mass_kg: [0.06, 0.09, 0.12, 0.15, 0.2]

# How success falls with the camera's exposure variation: Table I's
# locations in the paper's realism, the gain uniform in 1 +- 0 to 0.5.
# spatula sweep scenarios/sweeps/exposure.yaml --out runs/exposure
name: exposure
description: "Flip success against the camera's exposure variation, 0-0.5, common random numbers."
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
    realism.exposure_variation: [0, 0.1, 0.2, 0.3, 0.4, 0.5]

# How success falls with the camera's read noise: Table I's locations in the
# paper's realism, the noise fixed at 0 to 12 grey levels (one sigma, of 255).
# spatula sweep scenarios/sweeps/pixel_noise.yaml --out runs/pixel_noise
name: pixel_noise
description: "Flip success against the overhead camera's read noise, 0-12 grey levels, common random numbers."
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
    realism.pixel_noise_grey: [0, 2, 4, 6, 8, 10, 12]

# How success falls with the overhead camera's calibration error: Table I's
# locations in the paper's realism, its position error 0 to 6 mm and its
# rotation error 0 to 0.5 degrees (one sigma per axis) on a grid.
# spatula sweep scenarios/sweeps/camera_calibration.yaml --out runs/camera_calibration
name: camera_calibration
description: "Flip success against the camera's calibration error, 0-6 mm and 0-0.5 degrees, common random numbers."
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
    realism.camera_position_sigma_m: [0, 0.002, 0.004, 0.006]
    realism.camera_rotation_sigma_rad: [0, 0.0035, 0.007, 0.0087]

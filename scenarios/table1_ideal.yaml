# Table I (table1.yaml) in a perfect world, for comparison: the camera where
# its calibration says, a noiseless image, exact joint sensing without delay,
# the arm and the patty's thickness as the MJCF draws them. The draws of
# placement, grill height, frictions and the patty are table1.yaml's, trial
# for trial, and the robot is told the same.
name: table1_ideal
description: "Table I of the paper in a perfect world: exact sensing, the arm and camera as drawn."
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
realism: ideal

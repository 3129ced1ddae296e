# Table I with the flip's cone held longer: the cone holds for 65 % of the
# flip's nodes (default 60 %) so that the burger rides the blade for the
# paper's 60 % of the flip with room to spare. The blade centre stays within
# 0.3 m of the grill during the flip, which is now the default too (left
# free it rises about 0.5 m and the burger falls from there). Compare its
# report with table1's: same draws, same seed.
name: table1_low_flip
description: "Table I with the flip's cone held for 65 % of its nodes."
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
planner:
  flip_max_height_m: 0.3
  flip_contact_fraction: 0.65
vision: true

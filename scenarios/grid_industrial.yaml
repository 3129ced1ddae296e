# grid.yaml's 4 x 5 grid over the reachable grill, three trials each, in an
# ordinary cell (realism: industrial, scenarios/README.md) instead of a
# calibrated one: locations and a cell no tuning used.
name: grid_industrial
description: "A 4 x 5 grid over the reachable grill, three trials each, under the industrial realism profile."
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
realism: industrial

# The Slurm test's run: the smoke scenario's two locations, four perturbed
# trials each, so that each of 4 shards holds two trials.
name: slurm-eight
description: "Slurm test: two Table I locations, four perturbed trials each."
behavior: flip
trials: 4
seed: 7
locations:
  - [0.73, -0.18, 0.072]
  - [0.75,  0.00, 0.072]
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  grill_friction: [0.7, 0.9]
  burger_mass_kg: [0.09, 0.13]
  burger_diameter_m: [0.095, 0.105]
vision: true

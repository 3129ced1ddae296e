# Grill locations never used for tuning: a 4 x 5 grid over the whole
# reachable grill (custom numerics grill_reach_x and grill_reach_y of the
# kitchen, 0.55-0.95 m by -0.55-0.25 m, kept 3 cm inside), three trials
# each, with Table I's perturbations and the paper realism profile. Table I
# reports the paper's ten locations; this one says whether what works there
# carries to the rest of the grill.
name: grid
description: "A 4 x 5 grid over the reachable grill, three trials each, under the paper realism profile."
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
realism: paper
# What this scenario achieves today (60 of 60 scoops and pickups, 59 flips),
# on the lower end of the 95 % Wilson interval: 56 scoops or pickups, or 54
# flips of 60, fail. Three trials per location say nothing per location.
expect:
  total:
    scoop: {min_rate: 0.85, on: lower}
    pickup: {min_rate: 0.85, on: lower}
    flip: {min_rate: 0.8, on: lower}

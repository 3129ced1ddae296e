# The paper's Table I: ten locations widely spread over the grill, 10 trials
# each. Each trial draws the real variation Section V names: where the patty
# is put down, the grill height at the millimetre level, grease on the blade,
# stickiness of the grill, and the patty's size and mass. The planner sees
# the patty through the overhead camera and is told the grill height of the
# row (z); it does not know the rest: it plans for the nominal patty and
# grill and the greasiest blade of the range (0.35), in a cell with the
# imperfections of a calibrated industrial one (realism: paper, see
# scenarios/README.md). table1_ideal.yaml is the same in a perfect world.
name: table1
description: "Table I of the paper: scoop, pickup and flip success at ten grill locations."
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
realism: paper
# What this scenario achieves today, as CI gates on it (`spatula run` exits 3
# when one fails; not in the fingerprint). On the lower end of the 95 %
# Wilson interval: 100 of 100 scoops and pickups and 99 flips pass with
# room; about 95 scoops or pickups, 91 flips, or a location down to 7 of 10
# flips fail.
expect:
  total:
    scoop: {min_rate: 0.9, on: lower}
    pickup: {min_rate: 0.9, on: lower}
    flip: {min_rate: 0.85, on: lower}
  per_location:
    flip: {min_rate: 0.45, on: lower}

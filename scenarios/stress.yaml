# Beyond Table I: the same ten locations with every perturbation widened past
# what the paper's trials drew: 2 cm placement error, 3 mm grill height, a
# greasier or drier blade, a slicker or stickier grill, lighter and heavier,
# smaller and larger patties. For finding where the system breaks, not for
# comparing with the paper.
name: stress
description: "Table I's locations with every perturbation widened past the paper's."
behavior: flip
trials: 5
seed: 7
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
  position_m: 0.02
  grill_height_m: 0.003
  blade_friction: [0.2, 0.6]
  grill_friction: [0.5, 1.0]
  burger_mass_kg: [0.07, 0.16]
  burger_diameter_m: [0.09, 0.11]
vision: true
# What this scenario achieves today (48 scoops, 47 pickups and 47 flips of
# 50), on the lower end of the 95 % Wilson interval: 45 scoops or pickups,
# or 41 flips of 50, fail.
expect:
  total:
    scoop: {min_rate: 0.8, on: lower}
    pickup: {min_rate: 0.8, on: lower}
    flip: {min_rate: 0.7, on: lower}

# A robustness map of the whole reachable grill: a 10 x 8 grid (80
# locations) over the kitchen's grill_reach_x and grill_reach_y (0.55-0.95 m
# by -0.55-0.25 m), kept 3 cm inside, three trials each, with Table I's
# perturbations and the paper realism profile. Its map.png colours each
# location by its flip rate and shows the width of each rate's 95 %
# interval. 240 trials: about ten minutes of eight cores.
name: grid map
description: "A 10 x 8 grid over the whole reachable grill, three trials each, under the paper realism profile."
behavior: flip
trials: 3
seed: 23
locations: {grid: {x: [0.58, 0.92, 10], y: [-0.52, 0.22, 8], z: 0.072}}
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  grill_friction: [0.7, 0.9]
  burger_mass_kg: [0.09, 0.13]
  burger_diameter_m: [0.095, 0.105]
vision: true
realism: paper

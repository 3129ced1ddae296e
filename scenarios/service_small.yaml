# Small enough for CI: two patties, short cook times, one shift, with every
# perturbation drawn.
name: service_small
description: "CI service run: two patties, 20 s + 15 s each, one shift."
behavior: service
shifts: 1
seed: 5
cook_s: [20, 15]
burgers:
  - {at_s: 0, location: [0.73, -0.18, 0.072]}
  - {at_s: 4, location: [0.75,  0.00, 0.072]}
tray: [0.50, 0.57, 0.06]
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  grill_friction: [0.7, 0.9]
  burger_mass_kg: [0.09, 0.13]
  burger_diameter_m: [0.095, 0.105]
realism: paper

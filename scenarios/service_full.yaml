# A full grill: eight patties in two rows, each row put down in a burst of
# four within 6 s, side by side 13 cm apart (2.5-3.5 cm between rims for
# the patties drawn), cooked 60 s on the first side and 45 s on the second.
# The arm needs about 4 s a flip, so a burst's four flips cannot all be on
# time: service.md sets the schedule's error beside the least any schedule
# can reach.
name: full_grill
description: "A full grill: eight patties in two bursts of four, 13 cm apart, 60 s + 45 s each, four shifts."
behavior: service
shifts: 4
seed: 11
cook_s: [60, 45]
burgers:
  - {at_s: 0,  location: [0.62, -0.40, 0.072]}
  - {at_s: 2,  location: [0.62, -0.27, 0.072]}
  - {at_s: 4,  location: [0.62, -0.14, 0.072]}
  - {at_s: 6,  location: [0.62, -0.01, 0.072]}
  - {at_s: 24, location: [0.86, -0.40, 0.072]}
  - {at_s: 26, location: [0.86, -0.27, 0.072]}
  - {at_s: 28, location: [0.86, -0.14, 0.072]}
  - {at_s: 30, location: [0.86, -0.01, 0.072]}
tray: [0.50, 0.57, 0.06]
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  grill_friction: [0.7, 0.9]
  burger_mass_kg: [0.09, 0.13]
  burger_diameter_m: [0.095, 0.105]
realism: paper

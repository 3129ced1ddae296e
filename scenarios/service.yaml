# A lunch rush: five patties put down over half a minute, each cooked 90 s
# on its first side and 60 s on its second, one robot flipping them and
# carrying the finished ones to the tray, ten shifts each with its own draws.
# Each patty draws what Table I's trials draw (where it is put down, its size
# and mass); each shift draws the grill height, grease on the blade, the
# grill's stickiness and the cell's imperfections (realism: paper).
name: lunch_rush
description: "A grill service: five patties over 30 s, 90 s + 60 s each, ten shifts."
behavior: service
shifts: 10
seed: 3
cook_s: [90, 60]
burgers:
  - {at_s: 0,  location: [0.64, -0.33, 0.072]}
  - {at_s: 8,  location: [0.75,  0.00, 0.072]}
  - {at_s: 15, location: [0.70, -0.15, 0.072]}
  - {at_s: 22, location: [0.82, -0.40, 0.072]}
  - {at_s: 30, location: [0.66,  0.10, 0.072]}
tray: [0.50, 0.57, 0.06]
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  grill_friction: [0.7, 0.9]
  burger_mass_kg: [0.09, 0.13]
  burger_diameter_m: [0.095, 0.105]
realism: paper
# What this scenario achieves today (50 of 50 patties flipped and on the
# tray), on the lower end of the 95 % Wilson interval: 47 of 50 fail.
expect:
  total:
    flipped: {min_rate: 0.85, on: lower}
    transferred: {min_rate: 0.85, on: lower}

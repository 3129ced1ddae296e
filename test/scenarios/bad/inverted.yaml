name: x
behavior: flip
locations:
  - [0.75, 0.0, 0.072]
perturb:
  burger_mass_kg: [0.13, 0.09]

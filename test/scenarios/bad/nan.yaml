name: x
behavior: flip
locations:
  - [0.75, 0.0, 0.072]
perturb:
  grill_height_m: .nan

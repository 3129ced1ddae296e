name: x
behavior: flip
locations:
  - [0.75, 0.0, 0.072]
perturb:
  blade_friction: [0.35, 5]

# A sweep small enough for a test: one location, ideal world, no camera,
# two trials at each of two blade frictions.
name: sweep_tiny
behavior: flip
trials: 2
seed: 5
locations:
  - [0.75, 0.00, 0.072]
perturb:
  position_m: 0.004
realism: ideal
vision: false
sweep:
  vary:
    perturb.blade_friction: [0.3, 0.5]

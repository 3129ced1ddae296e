# A sweep small enough for a test of its shards: one location, two trials,
# two levels of the blade's friction.
name: tiny-sweep
behavior: flip
trials: 2
seed: 7
locations:
  - [0.73, -0.18, 0.072]
perturb:
  position_m: 0.005
vision: false
sweep:
  vary:
    perturb.blade_friction: [0.35, 0.5]

# A run small enough for a test, with a trial that fails: two trials at one
# location in the ideal world, planned from the true pose, on a blade far
# more slippery than the robot is told.
name: replay_tiny
behavior: flip
trials: 2
seed: 11
locations:
  - [0.75, 0.00, 0.072]
perturb:
  position_m: 0.004
  blade_friction: [0.05, 0.6]
belief:
  blade_friction: 0.6
realism: ideal
vision: false

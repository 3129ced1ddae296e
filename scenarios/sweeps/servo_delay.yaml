# How the flip's success falls with the servo's delay: Table I's locations
# in the paper's realism, the delay fixed at 0 to 8 ms (1 ms steps). Each
# level is a cell whose nominal latency is the level: the robot is told it
# (belief.control_delay_steps defaults to the middle of
# realism.control_delay_steps) and compensates it.
# spatula sweep scenarios/sweeps/servo_delay.yaml --out runs/servo_delay
name: servo_delay
description: "Flip success against the servo's control delay, 0-8 ms, common random numbers."
behavior: flip
trials: 10
seed: 11
locations:
  - [0.73, -0.18, 0.072]
  - [0.75,  0.00, 0.072]
  - [0.64, -0.33, 0.072]
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  grill_friction: [0.7, 0.9]
  burger_mass_kg: [0.09, 0.13]
  burger_diameter_m: [0.095, 0.105]
realism: paper
sweep:
  vary:
    realism.control_delay_steps: [0, 2, 4, 6, 8]

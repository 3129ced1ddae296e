# Table I in an ordinary cell (realism: industrial, scenarios/README.md): the
# same ten locations and draws of the world as table1.yaml, but a servo
# delayed 2-8 ms, a camera calibrated to 4 mm and 0.4 degrees, noisier and
# more variably exposed images, and an arm whose masses and friction are
# less well known. What the robot is told is unchanged but for the cell's
# nominal servo latency, 5 ms (the middle of 2-8 ms).
name: table1_industrial
description: "Table I of the paper in an ordinary cell (realism: industrial)."
behavior: flip
trials: 10
seed: 1
locations:
  - [0.64, -0.33, 0.073]
  - [0.75,  0.00, 0.073]
  - [0.76,  0.09, 0.072]
  - [0.64, -0.33, 0.072]
  - [0.68, -0.31, 0.072]
  - [0.69, -0.16, 0.072]
  - [0.73, -0.13, 0.072]
  - [0.73, -0.18, 0.072]
  - [0.75, -0.45, 0.072]
  - [0.84,  0.12, 0.072]
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  grill_friction: [0.7, 0.9]
  burger_mass_kg: [0.09, 0.13]
  burger_diameter_m: [0.095, 0.105]
vision: true
realism: industrial
# A regression gate on the 95 % intervals' lower ends, not the target
# (95 % flips): 96/100 scoops and 86/100 flips when it was set.
expect:
  total:
    scoop: {min_rate: 0.85, on: lower}
    pickup: {min_rate: 0.85, on: lower}
    flip: {min_rate: 0.7, on: lower}

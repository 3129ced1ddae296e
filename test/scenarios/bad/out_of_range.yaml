name: x
behavior: flip
trials: 5000
locations:
  - [0.75, 0.0, 0.072]

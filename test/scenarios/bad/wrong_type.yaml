name: x
behavior: flip
trials: many
locations:
  - [0.75, 0.0, 0.072]

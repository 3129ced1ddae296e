name: truncated
behavior: flip
trials: 1
locations:
  - [0.64, -0.33, 0.073]
  - [0.75,
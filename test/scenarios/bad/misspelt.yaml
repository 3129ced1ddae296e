name: x
behavior: flip
trails: 2
locations:
  - [0.75, 0.0, 0.072]

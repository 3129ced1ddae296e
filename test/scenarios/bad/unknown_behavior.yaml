name: x
behavior: juggle
locations:
  - [0.75, 0.0, 0.072]

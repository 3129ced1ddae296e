name: x
behavior: flip
locations:
  - [0.75, 0.0, 0.072]
expect:
  total:
    flipped: {min_rate: 0.9}

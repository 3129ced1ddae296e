name: x
behavior: flip
locations:
  - [0.75, 0.0, 0.072]
expect:
  total:
    flip: {min_rate: 90, on: lower}

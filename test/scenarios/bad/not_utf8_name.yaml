name: "Café grill"
behavior: flip
trials: 1
locations:
  - [0.75, 0.00, 0.072]

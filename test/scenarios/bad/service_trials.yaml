name: x
behavior: service
trials: 10
burgers:
  - {at_s: 0, location: [0.75, 0.0, 0.072]}

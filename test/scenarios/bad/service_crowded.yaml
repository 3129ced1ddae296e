name: x
behavior: service
burgers:
  - {at_s: 0, location: [0.70, 0.00, 0.072]}
  - {at_s: 8, location: [0.70, 0.05, 0.072]}

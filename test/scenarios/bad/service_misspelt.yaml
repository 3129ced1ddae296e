name: x
behavior: service
burgers:
  - {at_s: 0, location: [0.75, 0.0, 0.072]}
  - {at_s: 8, locaton: [0.70, -0.2, 0.072]}

name: x
behavior: service
burgers:
  - {at_s: 0, location: [0.62, -0.20, 0.072]}
  - {at_s: 2, location: [0.75, -0.20, 0.072]}
  - {at_s: 4, location: [0.88, -0.20, 0.072]}
  - {at_s: 6, location: [0.75, -0.07, 0.072]}
  - {at_s: 8, location: [0.75, -0.33, 0.072]}

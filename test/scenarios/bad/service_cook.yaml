name: x
behavior: service
shifts: 1
cook_s: [90, 1000]
burgers:
  - {at_s: 0, location: [0.75, 0.0, 0.072]}

name: x
behavior: service
burgers:
  - {at_s: 0, location: [0.75, 0.0, 0.072]}
tray: [0.50, 0.90, 0.06]

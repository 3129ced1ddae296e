# Fig. 6 of the paper: translate burger through six key points, three over
# the grill and three over the tray, one NLP per leg, the friction cone
# holding the patty on the flat blade throughout.
name: translate
description: "Fig. 6: carry a patty on the blade through three grill and three tray key points."
behavior: translate
trials: 3
seed: 1
waypoints:
  - [0.70, -0.30, 0.13]   # grill
  - [0.80,  0.00, 0.15]   # grill
  - [0.65,  0.20, 0.14]   # grill
  - [0.50,  0.50, 0.12]   # tray
  - [0.42,  0.62, 0.12]   # tray
  - [0.56,  0.64, 0.10]   # tray
perturb:
  position_m: 0.005        # where the patty sits on the blade
  blade_friction: [0.35, 0.5]
  burger_mass_kg: [0.09, 0.13]
  burger_diameter_m: [0.095, 0.105]

# A scenario saved in Latin-1: the comment says café.
name: latin1
behavior: flip
trials: 1
locations:
  - [0.75, 0.00, 0.072]

# a static gain: D alone (no states)
inputs: [y1, y2]
outputs: [u1, u2]
D:
  - [1, -2]
  - [0, 1]

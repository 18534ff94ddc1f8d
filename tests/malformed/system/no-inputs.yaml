# A valid SISO system file; each file in this folder breaks it in one way.
states: [x1, x2]
outputs: [y]
A:
  - [0, 1]
  - [-2, -3]
B:
  - []
  - []
C:
  - [1, 0]
D:
  - []

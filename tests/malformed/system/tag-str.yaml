# A valid SISO system file; each file in this folder breaks it in one way.
states: [x1, x2]
inputs: [u]
outputs: [y]
A:
  - [0, 1]
  - [!!str -2, -3]
B:
  - [0]
  - [1]
C:
  - [1, 0]
D:
  - [0]

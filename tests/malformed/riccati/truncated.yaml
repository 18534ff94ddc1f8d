# A valid CARE problem file; each file in this folder breaks it in one way.
type: continuous
A: [[0, 1], [0, 0]]
B: [[0], [1]]
Q: [[1, 0], [0, 1]]

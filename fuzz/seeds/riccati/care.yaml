# A valid CARE with a cross term (a seed for the Riccati-problem fuzz target).
type: continuous
description: double integrator
A: [[0, 1], [0, 0]]
B: [[0], [1]]
Q: [[1, 0], [0, 2]]
R: [[1]]
S: [[0.1], [0]]

# A valid discrete-time SISO loop (a seed for the system-file fuzz target).
description: "a sampled double integrator with a lead"
states: [x1, x2, x3]
inputs: [u]
outputs: [y]
sample_time_s: 0.01
A:
  - [1, 0.01, 0]
  - [0, 1, 0.01]
  - [0, 0, 0.5]
B:
  - [0]
  - [0.0001]
  - [1e-2]
C:
  - [1, 0, -2.5e-3]
D:
  - [0]

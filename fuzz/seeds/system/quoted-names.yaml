# Names that need quotes in YAML, and a UTF-8 name (a seed for the writer's round trip).
states: ["beta (rad)", 'p: roll rate', "r, yaw rate", φ]
inputs: ["δa"]
outputs: ["[phi]"]
A: [[-0.1, 0, -1, 0.14], [-3.1, -1.2, 0.4, 0], [1.5, -0.03, -0.2, 0], [0, 1, 0.04, 0]]
B: [[0], [1.8], [-0.1], [0]]
C: [[0, 0, 0, 1]]
D: [[0]]

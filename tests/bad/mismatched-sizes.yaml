# expect: [system -> stiffness] must be 2x2 like mass; got 3x3
system:
  mass: [[1.0, 0], [0, 1.0]]
  stiffness: [[2, -1, 0], [-1, 2, -1], [0, -1, 1]]
simulation: {duration: 1.0, step: 0.01}

# expect: [system -> damping] must be 2x2 like mass; got 1x1
system:
  mass: [[1.0, 0], [0, 1.0]]
  stiffness: [[2, -1], [-1, 1]]
  damping: [[0.1]]
simulation: {duration: 1.0, step: 0.01}

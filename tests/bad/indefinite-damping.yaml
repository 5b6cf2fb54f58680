# expect: [system -> damping] must be positive semi-definite
system: {mass: [[1.0, 0], [0, 1.0]], stiffness: [[2, -1], [-1, 1]], damping: [[0, 1], [1, 0]]}
simulation: {duration: 1.0, step: 0.01}

# expect: [system -> mass] must be positive definite
system: {mass: [[1.0, 2.0], [2.0, 1.0]], stiffness: [[2, -1], [-1, 1]]}
simulation: {duration: 1.0, step: 0.01}

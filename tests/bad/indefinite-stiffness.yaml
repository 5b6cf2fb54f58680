# expect: [system -> stiffness] must be positive semi-definite
system: {mass: [[1.0, 0], [0, 1.0]], stiffness: [[1, 3], [3, 1]]}
simulation: {duration: 1.0, step: 0.01}

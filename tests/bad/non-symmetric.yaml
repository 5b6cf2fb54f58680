# expect: [system -> stiffness] must be symmetric
system: {mass: [[1.0, 0], [0, 1.0]], stiffness: [[2, -1], [0, 1]]}
simulation: {duration: 1.0, step: 0.01}

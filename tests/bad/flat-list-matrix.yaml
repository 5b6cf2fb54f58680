# expect: [system -> mass] must be a square matrix written as a list of rows
system: {mass: [1.0, 2.0], stiffness: [[2, -1], [-1, 1]]}
simulation: {duration: 1.0, step: 0.01}

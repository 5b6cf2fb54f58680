# expect: [1] Keys should be strings
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}
1: one

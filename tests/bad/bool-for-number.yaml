# expect: [system -> stiffness] must be a number, not the boolean true
system: {mass: 1.0, stiffness: true}
simulation: {duration: 1.0, step: 0.01}

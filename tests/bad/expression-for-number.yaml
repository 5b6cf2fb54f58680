# expect: [system -> stiffness] must be a number, not the string '2*2'
system: {mass: 1.0, stiffness: 2*2}
simulation: {duration: 1.0, step: 0.01}

# expect: [system -> damping] must be >= 0 (got -0.1)
system: {mass: 1.0, damping: -0.1, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}

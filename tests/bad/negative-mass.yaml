# expect: [system -> mass] must be > 0 (got -1.0)
system: {mass: -1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}

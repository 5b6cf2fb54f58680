# expect: [simulation -> duration] must be > 0 (got 0.0)
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 0.0, step: 0.01}

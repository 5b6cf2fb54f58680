# expect: [simulation -> step] must be > 0 (got -0.01)
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: -0.01}

# expect: [simulation -> max_evaluations] must be > 0, not -3
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 2.0, step: 0.01, integrator: rk45, max_evaluations: -3}

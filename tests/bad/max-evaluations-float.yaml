# expect: [simulation -> max_evaluations] must be a whole number, not 100000.0 (write 100000)
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 2.0, step: 0.01, integrator: rk45, max_evaluations: 1.0e+5}

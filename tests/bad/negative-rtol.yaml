# expect: [simulation -> rtol] must be > 0 (got -1e-06)
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01, integrator: rk45, rtol: -1.0e-6}

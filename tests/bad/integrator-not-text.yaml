# expect: [simulation -> integrator] must be an integrator name, not 4
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01, integrator: 4}

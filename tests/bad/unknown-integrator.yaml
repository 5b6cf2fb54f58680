# expect: [simulation -> integrator] unknown integrator 'rk5'; did you mean 'rk45'?
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01, integrator: rk5}

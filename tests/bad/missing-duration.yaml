# expect: [simulation -> duration] is required
system: {mass: 1.0, stiffness: 4.0}
simulation: {step: 0.01}

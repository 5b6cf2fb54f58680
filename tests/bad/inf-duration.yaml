# expect: [simulation -> duration] must be a finite number, not inf
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: .Inf, step: 0.01}

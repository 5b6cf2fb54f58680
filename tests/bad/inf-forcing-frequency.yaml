# expect: [forcing -> frequency] must be a finite number, not inf
system: {mass: 1.0, stiffness: 4.0}
forcing: {amplitude: 1.0, frequency: .inf}
simulation: {duration: 1.0, step: 0.01}

# expect: [forcing -> amplitude] must be a finite number, not nan
system: {mass: 1.0, stiffness: 4.0}
forcing: {amplitude: .NaN, frequency: 1.0}
simulation: {duration: 1.0, step: 0.01}

# expect: [forcing -> frequency_ratio] needs a natural frequency, but this system has none
system: {mass: 1.0, stiffness: 0.0}
forcing: {amplitude: 1.0, frequency_ratio: 1.0}
simulation: {duration: 1.0, step: 0.01}

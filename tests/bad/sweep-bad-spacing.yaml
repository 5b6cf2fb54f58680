# expect: [sweep -> ratio -> spacing] must be one of
system: {mass: 1.0, stiffness: 4.0}
forcing: {amplitude: 1.0}
sweep: {ratio: {start: 0.1, stop: 3.0, spacing: logarithmic}}

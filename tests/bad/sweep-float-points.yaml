# expect: [sweep -> ratio -> points] must be a whole number, not 10.5
system: {mass: 1.0, stiffness: 4.0}
forcing: {amplitude: 1.0}
sweep: {ratio: {start: 0.1, stop: 3.0, points: 10.5}}

# expect: [sweep -> ratio -> stop] (0.5) must be greater than start (2)
system: {mass: 1.0, stiffness: 4.0}
forcing: {amplitude: 1.0}
sweep: {ratio: {start: 2.0, stop: 0.5, points: 100}}

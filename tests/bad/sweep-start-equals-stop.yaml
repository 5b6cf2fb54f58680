# expect: [sweep -> frequency -> stop] (1) must be greater than start (1)
system: {mass: 1.0, stiffness: 4.0}
forcing: {amplitude: 1.0}
sweep: {frequency: {start: 1.0, stop: 1.0, points: 100}}

# expect: [sweep -> reference] is required: the system has no natural frequency
system: {mass: 1.0, stiffness: 0.0}
forcing: {amplitude: 1.0}
sweep: {ratio: {start: 0.1, stop: 3.0}}

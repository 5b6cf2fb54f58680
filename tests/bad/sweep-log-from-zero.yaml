# expect: [sweep -> frequency -> start] must be > 0 for log spacing
system: {mass: 1.0, stiffness: 4.0}
forcing: {amplitude: 1.0}
sweep: {frequency: {start: 0.0, stop: 3.0, spacing: log}}

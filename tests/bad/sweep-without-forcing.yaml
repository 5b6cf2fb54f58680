# expect: [forcing] is required by `sweep:`
system: {mass: 1.0, stiffness: 4.0}
sweep: {ratio: {start: 0.1, stop: 3.0}}

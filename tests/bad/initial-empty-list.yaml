# expect: [initial] must hold at least one state
system: {mass: 1.0, stiffness: 4.0}
initial: []
simulation: {duration: 1.0, step: 0.01}

# expect: the number `1` is not a key's name; keys are words
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}
1: one

# expect: [simulation -> step] (2 s) must not exceed duration (1 s)
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 2.0}

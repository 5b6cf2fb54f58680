# expect: [simulation -> duration] must be a number, not the string '10 s'
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 10 s, step: 0.01}

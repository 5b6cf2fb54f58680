# expect: [simulation] must be a mapping of keys to values, not 5
system: {mass: 1.0, stiffness: 4.0}
simulation: 5

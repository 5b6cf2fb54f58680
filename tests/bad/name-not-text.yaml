# expect: [name] must be text, not 12
name: 12
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}

# expect: [system] must be a mapping
system: [1.0, 4.0]
simulation: {duration: 1.0, step: 0.01}

# expect: [system] must be a mapping
system:
simulation: {duration: 1.0, step: 0.01}

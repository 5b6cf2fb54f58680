# expect: [system] is required
simulation: {duration: 1.0, step: 0.01}

# expect: [system] appears twice; keep one
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}
system: {mass: 2.0, stiffness: 4.0}

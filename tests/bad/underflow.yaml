# expect: [system -> damping] 1e-400 is below the range of double precision
system: {mass: 1.0, damping: 1e-400, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}

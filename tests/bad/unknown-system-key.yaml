# expect: [system -> stifness] unknown key 'stifness'; did you mean 'stiffness'?
system: {mass: 1.0, stiffness: 4.0, stifness: 4.0}
simulation: {duration: 1.0, step: 0.01}

# expect: [simulaton] unknown key 'simulaton'; did you mean 'simulation'?
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}
simulaton: {duration: 1.0, step: 0.01}

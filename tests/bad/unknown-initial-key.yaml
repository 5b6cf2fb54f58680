# expect: [initial -> velocty] unknown key 'velocty'; did you mean 'velocity'?
system: {mass: 1.0, stiffness: 4.0}
initial: {velocty: 1.0}
simulation: {duration: 1.0, step: 0.01}

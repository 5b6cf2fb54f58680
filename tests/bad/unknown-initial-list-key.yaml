# expect: [initial -> 1 -> displacment] unknown key 'displacment'; did you mean 'displacement'?
system: {mass: 1.0, stiffness: 4.0}
initial:
  - {displacement: 1.0}
  - {displacment: 2.0}
simulation: {duration: 1.0, step: 0.01}

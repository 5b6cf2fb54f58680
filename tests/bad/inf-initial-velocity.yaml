# expect: [initial -> 1 -> velocity] must be a finite number, not -inf
system: {mass: 1.0, stiffness: 4.0}
initial:
  - {displacement: 1.0}
  - {velocity: -.inf}
simulation: {duration: 1.0, step: 0.01}

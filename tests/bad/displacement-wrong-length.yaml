# expect: [initial -> displacement] must have 2 entries, one per degree of freedom; got 3
system: {mass: [[1.0, 0], [0, 1.0]], stiffness: [[2, -1], [-1, 1]]}
initial: {displacement: [0.1, 0.2, 0.3]}
simulation: {duration: 1.0, step: 0.01}

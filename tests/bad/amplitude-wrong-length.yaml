# expect: [forcing -> amplitude] must have 2 entries, one per degree of freedom; got 3
system: {mass: [[1.0, 0], [0, 1.0]], stiffness: [[2, -1], [-1, 1]]}
forcing: {amplitude: [1, 2, 3], frequency: 1.0}
simulation: {duration: 1.0, step: 0.01}

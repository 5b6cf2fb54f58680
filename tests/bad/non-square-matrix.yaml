# expect: [system -> stiffness] must be square: 2 rows but row lengths 2x3
system: {mass: [[1.0, 0], [0, 1.0]], stiffness: [[2, -1], [-1, 1, 0]]}
simulation: {duration: 1.0, step: 0.01}

# expect: [initial -> displacement] must be a number or a list of numbers; found inf in it
system: {mass: [[1.0, 0], [0, 1.0]], stiffness: [[2, -1], [-1, 1]]}
initial: {displacement: [0.0, .inf]}
simulation: {duration: 1.0, step: 0.01}

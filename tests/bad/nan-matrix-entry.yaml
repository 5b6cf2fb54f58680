# expect: [system -> stiffness] must be a number or a matrix of numbers; found nan in it
system: {mass: [[1.0, 0], [0, 1.0]], stiffness: [[2, .nan], [.nan, 1]]}
simulation: {duration: 1.0, step: 0.01}

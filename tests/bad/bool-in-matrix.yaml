# expect: [system -> mass] must be a number or a matrix of numbers; found the boolean false in it
system: {mass: [[1.0, false], [false, 1.0]], stiffness: [[2, -1], [-1, 1]]}
simulation: {duration: 1.0, step: 0.01}

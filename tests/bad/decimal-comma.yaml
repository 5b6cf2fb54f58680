# expect: [system -> stiffness] must be a number, not the string '4,5' (decimal point, not comma: 4.5)
system:
  mass: 1.0
  stiffness: 4,5
simulation: {duration: 1.0, step: 0.01}

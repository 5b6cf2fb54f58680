# expect: is not valid YAML (line 4, column 2)
system:
  mass: 1.0
 stiffness: 4.0
simulation: {duration: 1.0, step: 0.01}

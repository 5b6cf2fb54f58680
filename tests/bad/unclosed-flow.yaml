# expect: is not valid YAML: the `{` at column 9 is not closed (found `:` at line 3, column 11); add the `}`
system: {mass: 1.0, stiffness: 4.0
simulation: {duration: 1.0, step: 0.01}

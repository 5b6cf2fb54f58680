# expect: is not valid YAML: `mass 1.0` has no `:` after its key; write `mass: 1.0`
system:
  mass 1.0
  stiffness: 4.0
simulation: {duration: 1.0, step: 0.01}

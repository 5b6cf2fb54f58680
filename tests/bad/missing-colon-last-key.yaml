# expect: is not valid YAML: `stiffness 4.0` has no `:` after its key; write `stiffness: 4.0`
system:
  mass: 1.0
  stiffness 4.0
simulation: {duration: 1.0, step: 0.01}

# expect: is not valid YAML: `stiffness: 4.0` is indented more than `mass: 1.0` above it
system:
  mass: 1.0
    stiffness: 4.0
simulation: {duration: 1.0, step: 0.01}

# expect: is not valid YAML: `stiffness: 4.0` is indented by 1 space, unlike the lines above it (0 or 2)
system:
  mass: 1.0
 stiffness: 4.0
simulation: {duration: 1.0, step: 0.01}

# expect: [system] `~` (null) is not a key's name
system:
  mass: 1.0
  stiffness: 4.0
  ~: 2
simulation: {duration: 1.0, step: 0.01}

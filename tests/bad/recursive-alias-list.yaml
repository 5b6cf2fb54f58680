# expect: contains a YAML alias that refers to itself
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}
initial: &s [*s]

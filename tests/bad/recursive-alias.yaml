# expect: contains a YAML alias that refers to itself
system: &loop {mass: 1.0, stiffness: 4.0, again: *loop}
simulation: {duration: 1.0, step: 0.01}

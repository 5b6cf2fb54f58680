# expect: needs a `simulation:` section, a `sweep:` section, or both
system: {mass: 1.0, stiffness: 4.0}

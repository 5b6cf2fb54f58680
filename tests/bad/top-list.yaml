# expect: must be a mapping of sections (system:, simulation:, ...), not a list
- system: {mass: 1.0, stiffness: 4.0}
- simulation: {duration: 1.0, step: 0.01}

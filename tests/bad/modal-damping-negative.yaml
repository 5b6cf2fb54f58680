# expect: [system -> damping -> modal] damping ratios must be >= 0
system: {mass: [[1.0, 0], [0, 1.0]], stiffness: [[2, -1], [-1, 1]], damping: {modal: -0.02}}
simulation: {duration: 1.0, step: 0.01}

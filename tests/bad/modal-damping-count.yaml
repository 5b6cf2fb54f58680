# expect: [system -> damping -> modal] must be one ratio or 2 (one per mode); got 3
system: {mass: [[1.0, 0], [0, 1.0]], stiffness: [[2, -1], [-1, 1]], damping: {modal: [0.01, 0.02, 0.03]}}
simulation: {duration: 1.0, step: 0.01}

# expect: [simulation -> step] appears twice; keep one
system: {mass: 1.0, stiffness: 4.0}
simulation:
  duration: 1.0
  step: 0.01
  step: 0.1

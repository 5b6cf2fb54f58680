# expect: [simulation -> step] gives 2,000,001 output times, over the limit of 1,000,000
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 2000.0, step: 0.001}

# expect: [base -> acceleration] `time` must be strictly increasing
system: {mass: 1.0, stiffness: 4.0}
base:
  acceleration: {type: table, time: [0.0, 0.2, 0.1], values: [0.0, 1.0, 0.0]}
simulation: {duration: 1.0, step: 0.01}

# expect: [simulation -> step] gives 1 DOF x 500,001 output times x 3 initial states = 1,500,003 values to write, over the limit of 1,000,000
system: {mass: 1.0, stiffness: 1.0}
initial: [{displacement: 1}, {displacement: 2}, {velocity: 1}]
simulation: {duration: 500.0, step: 0.001}

# expect: [name] must be letters, digits, '-', '_' and single inner dots only (it names the output folder); got ''
name: ""
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}

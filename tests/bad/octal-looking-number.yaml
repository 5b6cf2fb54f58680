# expect: [system -> stiffness] must be a number, not the string '0x10' (write numbers in decimal: 16)
system: {mass: 1.0, stiffness: 0x10}
simulation: {duration: 1.0, step: 0.01}

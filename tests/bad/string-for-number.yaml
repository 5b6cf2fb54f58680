# expect: [system -> mass] must be a number, not the string '1.0' (write numbers without quotes)
system: {mass: "1.0", stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}

# expect: [system] `1,5` is read as the value 1 and a key 5: a comma inside a number? write 1.5 with a decimal point
system: {mass: 1.0, stiffness: 1,5}
simulation: {duration: 1.0, step: 0.01}

# expect: comes after `...` (line 4), which ends the document
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}
...
garbage: [

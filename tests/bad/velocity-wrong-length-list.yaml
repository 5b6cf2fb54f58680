# expect: [initial -> 1 -> velocity] must have 3 entries, one per degree of freedom; got 2
system: {chain: {masses: [1, 1, 1], springs: [1, 1, 1]}}
initial:
  - {velocity: [0, 0, 1]}
  - {velocity: [0, 1]}
simulation: {duration: 1.0, step: 0.01}

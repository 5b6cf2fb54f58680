# expect: [system -> chain -> springs] must all be >= 0
system: {chain: {masses: [1, 1], springs: [1, -1]}}
simulation: {duration: 1.0, step: 0.01}

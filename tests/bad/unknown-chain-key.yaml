# expect: [system -> chain -> spring] unknown key 'spring'; did you mean 'springs'?
system: {chain: {masses: [1, 1], springs: [1, 1], spring: [1, 1]}}
simulation: {duration: 1.0, step: 0.01}

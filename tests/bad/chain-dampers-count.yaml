# expect: [system -> chain -> dampers] needs as many entries as springs (3); got 1
system: {chain: {masses: [1, 1, 1], springs: [1, 1, 1], dampers: [0.1]}}
simulation: {duration: 1.0, step: 0.01}

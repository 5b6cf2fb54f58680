# expect: [system -> chain -> springs] needs 3 entries (left wall only) or 4 (walls at both ends) for 3 masses; got 2
system: {chain: {masses: [1, 1, 1], springs: [1, 1]}}
simulation: {duration: 1.0, step: 0.01}

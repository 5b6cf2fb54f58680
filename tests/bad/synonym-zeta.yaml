# expect: [system -> zeta] unknown key 'zeta'; did you mean 'damping_ratio'?
system: {natural_frequency: 2.0, zeta: 0.05}
simulation: {duration: 1.0, step: 0.01}

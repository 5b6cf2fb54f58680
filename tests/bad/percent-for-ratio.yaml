# expect: [system -> damping_ratio] must be a number, not the string '5%' (write 0.05)
system: {natural_frequency: 2.0, damping_ratio: 5%}
simulation: {duration: 1.0, step: 0.01}

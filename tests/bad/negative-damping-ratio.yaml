# expect: [system -> damping_ratio] must be >= 0 (got -0.05)
system: {natural_frequency: 1.0, damping_ratio: -0.05}
simulation: {duration: 1.0, step: 0.01}

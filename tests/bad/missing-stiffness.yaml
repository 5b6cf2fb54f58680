# expect: [system] needs stiffness (N/m) with mass (kg), or natural_frequency (rad/s)
system: {mass: 1.0}
simulation: {duration: 1.0, step: 0.01}

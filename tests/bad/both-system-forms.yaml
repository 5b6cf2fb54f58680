# expect: [system] give either stiffness/damping or natural_frequency/damping_ratio, not both
system: {mass: 1.0, stiffness: 4.0, natural_frequency: 2.0}
simulation: {duration: 1.0, step: 0.01}

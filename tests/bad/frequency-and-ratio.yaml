# expect: [forcing] give exactly one of frequency (rad/s) or frequency_ratio (omega / omega_n); both given
system: {mass: 1.0, stiffness: 4.0}
forcing: {amplitude: 1.0, frequency: 2.0, frequency_ratio: 1.0}
simulation: {duration: 1.0, step: 0.01}

# expect: [forcing] needs frequency (rad/s) or frequency_ratio (omega / omega_n) for the time simulation; neither given
system: {mass: 1.0, stiffness: 4.0}
forcing: {amplitude: 1.0}
simulation: {duration: 1.0, step: 0.01}

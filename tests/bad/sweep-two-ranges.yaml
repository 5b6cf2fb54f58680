# expect: [sweep] give exactly one of ratio (omega / reference), frequency (rad/s) or frequency_hz (Hz) ranges
system: {mass: 1.0, stiffness: 4.0}
forcing: {amplitude: 1.0}
sweep: {ratio: {start: 0.1, stop: 3.0}, frequency: {start: 0.1, stop: 3.0}}

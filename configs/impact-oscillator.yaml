# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Impact oscillator: forced at resonance, a stiff stop 0.5 m away caps the swing that would grow to 5 m"
system:
  mass: 1.0          # kg
  damping: 0.02      # N s/m
  stiffness: 1.0     # N/m
nonlinear:
  - {type: stop, dof: 1, gap: 0.5, stiffness: 100.0, side: positive}   # m, N/m
forcing:
  amplitude: [0.1]   # N
  frequency: 1.0     # rad/s: the linear resonance (steady amplitude F / (c omega) = 5 m)
initial:
  displacement: 0.0  # m
  velocity: 0.0      # m/s
simulation:
  duration: 150.0    # s
  step: 0.005        # s: 126 steps per contact period 2 pi / sqrt(101)
  integrator: rk4    # against the adaptive reference, contact onsets located by events

# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Free Duffing oscillator x'' + x + x^3 = 0: the larger the swing, the shorter the period (exact: 4 K(p) / omega)"
system:
  mass: 1.0          # kg
  stiffness: 1.0     # N/m
nonlinear:
  - {type: cubic_spring, dof: 1, coefficient: 1.0}   # k3 x^3 [N/m^3]: hardening
initial:             # three amplitudes [m], released from rest
  - {displacement: 0.5}
  - {displacement: 1.5}
  - {displacement: 3.0}
simulation:
  duration: 20.0     # s
  step: 0.005        # s
  integrator: rk4    # against the exact reference x = A cn(omega t | p)

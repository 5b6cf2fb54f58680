# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Coulomb friction (DOF 1) loses 4F/k per cycle, a straight-line envelope; viscous damping (DOF 2) a fixed fraction, an exponential"
system:              # two uncoupled 1 Hz oscillators with the same first-cycle loss
  mass: [[1, 0], [0, 1]]               # kg
  stiffness: [[39.47842, 0], [0, 39.47842]]   # N/m: (2 pi)^2, 1 Hz
  damping: [[0, 0], [0, 0.2107]]       # N s/m: viscous on DOF 2 only, 10 % per cycle
nonlinear:
  - {type: coulomb_friction, dof: 1, force: 1.0}   # N: F/k = 25.3 mm, 4F/k = 0.1 m per cycle
initial:
  displacement: [1.0, 1.0]   # m
  velocity: [0.0, 0.0]       # m/s
simulation:
  duration: 12.0     # s: the friction oscillator sticks after 10 cycles
  step: 0.001        # s
  integrator: rk4    # against the adaptive reference, stick-slip located by events

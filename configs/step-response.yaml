# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Step response: 10 N on x'' + 2x' + 100x overshoots the static 0.1 m by e^(-pi zeta / sqrt(1 - zeta^2)) = 73 %"
# A 1-DOF oscillator (omega_n = 10 rad/s, zeta = 0.1) loaded at t = 0 by a constant force
# F0 = 10 N: x(t) = F0/k [1 - e^(-zeta omega_n t) (cos omega_d t + zeta/sqrt(1 - zeta^2)
# sin omega_d t)], peak 0.1729 m at t = pi / omega_d = 0.3157 s, settling on F0/k = 0.1 m.
# `springmass compare configs/step-response.yaml` puts every method beside the exact
# reference (the matrix exponential of the piecewise-constant load).
system:
  mass: 1.0          # kg
  damping: 2.0       # N s/m: zeta = c / (2 sqrt(k m)) = 0.1
  stiffness: 100.0   # N/m: omega_n = 10 rad/s
forcing:
  type: step
  amplitude: 10.0    # N
  start: 0.0         # s
initial:
  displacement: 0.0  # m
  velocity: 0.0      # m/s
simulation:
  duration: 10.0     # s: 23 time constants 1/(zeta omega_n)
  step: 0.01         # s
  integrator: rk4

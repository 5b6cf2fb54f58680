# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Underdamped: x'' + 0.2x' + 1.01x = 0 decays as e^(-0.1t) while oscillating at 1 rad/s"
system:
  mass: 1.0          # kg
  damping: 0.2       # N s/m
  stiffness: 1.01    # N/m
initial:
  displacement: 1.0  # m
  velocity: 0.0      # m/s
simulation:
  duration: 50.0     # s
  step: 0.01         # s
  integrator: rk4

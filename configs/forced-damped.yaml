# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Forced and damped: x'' + 3x' + 2x = cos t forgets its start and settles on 0.3 sin t + 0.1 cos t"
system:
  mass: 1.0
  damping: 3.0
  stiffness: 2.0
forcing:
  amplitude: 1.0     # N
  frequency: 1.0     # rad/s
initial:             # four starting points, one steady state
  - {displacement: 1.0, velocity: 0.0}
  - {displacement: -2.0, velocity: 0.0}
  - {displacement: -5.0, velocity: 0.0}
  - {displacement: 5.0, velocity: 0.0}
simulation:
  duration: 20.0
  step: 0.01
  integrator: rk4

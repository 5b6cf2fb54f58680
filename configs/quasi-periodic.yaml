# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Forced at sqrt(2) times the natural frequency: quasi-periodic, the motion never repeats"
system:
  natural_frequency: 1.0
forcing:
  amplitude: 1.0
  frequency_ratio: 1.4142135623730951   # sqrt(2)
initial:
  displacement: 0.0
  velocity: 0.0
simulation:
  duration: 150.0
  step: 0.01
  integrator: rk4

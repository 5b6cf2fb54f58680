# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Forced at 1.5 times the natural frequency: periodic (period 4 pi), not a pure sine"
system:
  natural_frequency: 1.0   # rad/s (mass 1 kg)
forcing:
  amplitude: 1.0
  frequency_ratio: 1.5
initial:
  displacement: 0.0
  velocity: 0.0
simulation:
  duration: 60.0
  step: 0.01
  integrator: rk4

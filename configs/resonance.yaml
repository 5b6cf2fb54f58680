# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Resonance: undamped, forced at its natural frequency, the amplitude grows as t sin(t) / 2"
system:
  mass: 1.0
  damping: 0.0
  stiffness: 1.0
forcing:
  amplitude: 1.0
  frequency_ratio: 1.0
initial:
  displacement: 0.0
  velocity: 0.0
simulation:
  duration: 60.0
  step: 0.01
  integrator: rk4

# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Undamped, forced from rest: beats that slow and swell as the forcing ratio nears 1, then resonance"
# x'' + x = cos(r t), x(0) = x'(0) = 0: x = (cos rt - cos t) / (1 - r^2) for r != 1, whose
# envelope 2 / |1 - r^2| |sin((1 - r) t / 2)| beats with period 2 pi / |1 - r|; r = 1 gives
# t sin(t) / 2.
system:
  mass: 1.0
  damping: 0.0
  stiffness: 1.0
forcing:
  amplitude: 1.0
  frequency_ratio: 0.8
initial:
  displacement: 0.0
  velocity: 0.0
simulation:
  duration: 120.0
  step: 0.02
  integrator: exact
study:
  vary:
    forcing.frequency_ratio: [0.7, 0.8, 0.9, 1.0]

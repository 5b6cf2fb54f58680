# yaml-language-server: $schema=../schema/springmass.schema.json
name: beats
title: "Beats: undamped oscillator forced at 0.9 of its natural frequency"
system:
  mass: 1.0          # kg
  damping: 0.0       # N s/m
  stiffness: 1.0     # N/m
forcing:
  amplitude: 1.0     # N; F(t) = amplitude cos(omega t + phase)
  frequency_ratio: 0.9
initial:
  displacement: 0.0
  velocity: 0.0
simulation:
  duration: 150.0    # s: two beat periods 2 pi / 0.05 of about 126 s... and a bit
  step: 0.01
  integrator: rk4

# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Ten equal masses fixed at both ends: ten modes, w_j = 2 sqrt(k/m) sin(j pi / 22)"
system:
  chain:
    masses: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]                          # kg
    springs: [100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100]  # N/m, 11: walls at both ends
    dampers: [0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05]  # N s/m
forcing:
  amplitude: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0]   # N on the first mass
  frequency_ratio: 1.0                          # at the lowest mode
initial:
  displacement: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  velocity: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
simulation:
  duration: 60.0
  step: 0.005
  integrator: rk4
sweep:
  ratio: {start: 0.1, stop: 8.0, points: 3000, spacing: log}

# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Two-DOF (the paper's system): two resonances, a notch where each mass stands still, 180-degree phase flips"
system:
  mass: [[2, 0], [0, 3]]                          # kg
  stiffness: [[2, -1], [-1, 1]]                   # N/m: wall - k1 = 1 - m1 - k2 = 1 - m2
  damping: [[0.003, -0.001], [-0.001, 0.001]]     # N s/m: c1 = 0.002, c2 = 0.001 (not proportional)
forcing:
  amplitude: [2, 1]                               # N on mass 1 and mass 2
  frequency: 0.5                                  # rad/s, for the time simulation
initial:
  displacement: [0, 0]
  velocity: [0, 0]
simulation:
  duration: 100.0
  step: 0.02
  integrator: rk4
sweep:
  ratio: {start: 0.05, stop: 4.0, points: 2000, spacing: linear}   # omega / lowest omega_n

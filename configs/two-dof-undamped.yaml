# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Two-DOF without damping: infinite peaks at the natural frequencies, exact zeros at the anti-resonances"
system:
  mass: [[2, 0], [0, 3]]           # kg
  stiffness: [[2, -1], [-1, 1]]    # N/m
  damping: [[0, 0], [0, 0]]        # a zero damping matrix is valid: K - w^2 M is singular only at w_i
forcing:
  amplitude: [2, 1]                # N
  frequency: 0.5                   # rad/s, for the time simulation
initial:
  displacement: [0, 0]
  velocity: [0, 0]
simulation:
  duration: 100.0
  step: 0.02
  integrator: exact
sweep:
  ratio: {start: 0.05, stop: 4.0, points: 2000, spacing: linear}

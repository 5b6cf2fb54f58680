# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Two masses, three springs, three dampers between two walls: wall - k1/c1 - m1 - k2/c2 - m2 - k3/c3 - wall"
system:
  chain:
    masses: [2, 3]                 # kg
    springs: [1, 1, 0.5]           # N/m: n + 1 springs, so walls at both ends
    dampers: [0.02, 0.01, 0.005]   # N s/m, in parallel with the springs
forcing:
  amplitude: [1, 0]                # N, on mass 1 only
  frequency_ratio: 1.0             # at the lowest natural frequency
initial:
  displacement: [0.5, 0]
  velocity: [0, 0]
simulation:
  duration: 300.0
  step: 0.05
  integrator: rk4
sweep:
  ratio: {start: 0.1, stop: 3.0, points: 1500, spacing: linear}

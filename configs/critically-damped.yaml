# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Critically damped: x'' + 2x' + x = 0 returns to rest as (1 + t) e^(-t), fastest and without overshoot"
# The same mass, stiffness (omega_n = 1 rad/s) and start as overdamped.yaml and, within
# 0.5% in omega_n, underdamped.yaml: x stays below 1% of its start after t = 6.64 s (the
# root of (1 + t) e^(-t) = 0.01), before the overdamped 9.79 s and the underdamped 44.6 s.
system:
  mass: 1.0          # kg
  damping: 2.0       # N s/m: c = 2 sqrt(k m), a repeated root s = -1
  stiffness: 1.0     # N/m
initial:
  displacement: 1.0  # m
  velocity: 0.0      # m/s
simulation:
  duration: 12.0
  step: 0.01
  integrator: rk4

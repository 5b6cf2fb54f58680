# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Ueda's oscillator x'' + 0.05 x' + x^3 = 7.5 cos t: chaos, its Poincaré section a cloud on a strange attractor"
system:
  mass: 1.0          # kg
  damping: 0.05      # N s/m
  stiffness: 0.0     # N/m: no linear spring
nonlinear:
  - {type: cubic_spring, dof: 1, coefficient: 1.0}   # N/m^3
forcing:
  amplitude: [7.5]   # N
  frequency: 1.0     # rad/s: period 2 pi s
initial:
  displacement: 0.0  # m
  velocity: 0.0      # m/s
simulation:
  duration: 1256.6370614359173   # s: 200 forcing periods
  step: 0.12566370614359174      # s: 50 steps per period (the section needs a whole number)
  integrator: exact  # the reference, DOP853 at rtol 1e-12: chaos amplifies any other error
  poincare: {transient_periods: 50}   # then one point per period: 150 points

title: "Critically damped: x'' + 2x' + x = 0 returns to rest as (1 + t) e^(-t), without overshoot"
system:
  mass: 1.0
  damping: 2.0       # c = 2 sqrt(k m): a repeated root s = -1
  stiffness: 1.0
initial:
  displacement: 1.0
  velocity: 0.0
simulation:
  duration: 12.0
  step: 0.01
  integrator: rk4

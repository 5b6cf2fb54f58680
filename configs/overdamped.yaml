# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Overdamped: x'' + 2.5x' + x = 0 creeps back as (4e^(-t/2) - e^(-2t)) / 3, roots -1/2 and -2"
# The same mass (1 kg), stiffness (1 N/m, omega_n = 1 rad/s) and start (x = 1 m at rest) as
# critically-damped.yaml, with 1.25 times its damping (zeta = 1.25): s^2 + 2.5 s + 1 has the
# roots -1/2 and -2, and x(0) = 1, x'(0) = 0 give x = (4 e^(-t/2) - e^(-2t)) / 3. The slow
# root -1/2 makes it return later than the critically damped (1 + t) e^(-t): below 1% of the
# start after t = 9.79 s, against 6.64 s.
system:
  mass: 1.0          # kg
  damping: 2.5       # N s/m: c = 2 zeta sqrt(k m) with zeta = 1.25
  stiffness: 1.0     # N/m
initial:
  displacement: 1.0  # m
  velocity: 0.0      # m/s
simulation:
  duration: 12.0
  step: 0.01
  integrator: rk4

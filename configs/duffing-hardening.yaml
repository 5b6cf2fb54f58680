# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Hardening Duffing x'' + 0.05 x' + x + x^3 = 0.1 cos(omega t): the S-curve and its jumps, sweep up and sweep down"
# One DOF, m = 1 kg, k = 1 N/m (omega_n = 1 rad/s), c = 0.05 N s/m (zeta = c / (2 sqrt(k m))
# = 0.025), k3 = 1 N/m^3 (hardening), F = 0.1 N.
# One-harmonic balance, x = A cos(omega t - phi):
#   ((k - m omega^2) A + 3/4 k3 A^3)^2 + (c omega A)^2 = F^2.
# Linear peak F / (c omega_n) = 2 m, but the spring hardens: the backbone
# omega^2 = (k + 3/4 k3 A^2) / m bends the peak right; the top of the curve lies near
# c omega A = F on the backbone, A ~ 1.3 m at omega ~ 1.52 rad/s. Between the two folds
# (omega ~ 1.17 and ~ 1.52 rad/s) three periodic responses coexist, the middle one
# unstable: a sweep up follows the upper branch to omega ~ 1.52 and drops; a sweep down
# follows the lower one to omega ~ 1.17 and leaps up. The stepped-sine experiment (time
# domain, up then down, each step from the last steady state) is run beside the curve and
# checked against it: jumps within 1 %, amplitudes within 1e-3 away from the jumps.
system:
  mass: 1.0          # kg
  stiffness: 1.0     # N/m
  damping: 0.05      # N s/m
nonlinear:
  - {type: cubic_spring, dof: 1, coefficient: 1.0}   # k3 x^3 [N/m^3]
forcing:
  amplitude: [0.1]   # N, F cos(omega t) at every frequency of the sweep
sweep:
  ratio: {start: 0.5, stop: 2.0, points: 400}   # omega / omega_n; points bounds the continuation
  harmonics: 7       # odd harmonics 3, 5, 7 of the cubic spring are kept
  method: harmonic-balance
  stepped_sine: {points: 31}   # the experiment up and down 31 frequencies of the range

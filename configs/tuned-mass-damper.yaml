# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Tuned mass damper (Den Hartog): optimal tuning and damping give two equal, low peaks"
# Main system m = 1 kg, k = 1 N/m: Omega_n = sqrt(k / m) = 1 rad/s. Mass ratio mu = m_a / m = 0.05.
# Den Hartog's optimum for a harmonic force on the main mass (his damping ratio is relative to
# the MAIN system's frequency: zeta = c_a / (2 m_a Omega_n), not to the absorber's own):
#   tuning  f = w_a / Omega_n = 1 / (1 + mu) = 0.952381  -> k_a = m_a (f Omega_n)^2 = 0.0453515 N/m
#   damping zeta = sqrt(3 mu / (8 (1 + mu)^3)) = 0.127267 -> c_a = 2 m_a Omega_n zeta = 0.0127267 N s/m
# Both peaks then sit near the fixed points' height |X| k / F = sqrt(1 + 2 / mu) = 6.40, against
# an unbounded peak without the absorber.
system:
  chain:
    masses: [1.0, 0.05]
    springs: [1.0, 0.045351473922902494]
    dampers: [0.0, 0.012726725805353542]
forcing:
  amplitude: [1.0, 0.0]            # N on the main mass
  frequency: 1.0                   # rad/s, for the time simulation
initial:
  displacement: [0, 0]
  velocity: [0, 0]
simulation:
  duration: 200.0
  step: 0.02
  integrator: rk4
sweep:
  reference: 1.0                   # ratio = omega / (main mass's own 1 rad/s)
  ratio: {start: 0.6, stop: 1.4, points: 800, spacing: linear}

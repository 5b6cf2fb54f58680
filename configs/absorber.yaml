# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Vibration absorber started in its steady state: an undamped mass tuned to the forcing holds the main mass still"
# Main mass m = 1 kg on k = 1 N/m would resonate at 1 rad/s. The absorber m_a = 0.1 kg on
# k_a = m_a w^2 = 0.1 N/m is tuned to w = 1 rad/s: at that frequency the main mass's
# response X_1 = (k_a - m_a w^2) F / det is exactly zero (an anti-resonance) and the
# absorber moves with X_2 = -F / k_a = -10 m, its spring force cancelling the load.
# Initial state, derived by hand: x_1(t) = 0 and x_2(t) = -(F / k_a) cos(w t) solve both
#   m x_1'' + k x_1 + k_a (x_1 - x_2) = F cos(w t):  0 + 0 + 0.1 (10 cos t) = cos t
#   m_a x_2'' + k_a (x_2 - x_1) = 0:                  0.1 (10 cos t) - 0.1 (10 cos t) = 0
# so starting from x_1 = 0, x_2 = -10 m, v_1 = v_2 = 0 the main mass never moves. Started
# from rest instead, it would swing at +-3 m for ever: an undamped system keeps the free
# vibration at its natural frequencies (0.854 and 1.171 rad/s) that the start excites.
system:
  chain:
    masses: [1.0, 0.1]             # main mass, absorber
    springs: [1.0, 0.1]            # wall - k - m - k_a - m_a (free end)
    dampers: [0.0, 0.0]
forcing:
  amplitude: [1.0, 0.0]            # N on the main mass
  frequency: 1.0                   # rad/s: the absorber's tuning
initial:
  displacement: [0, -10.0]         # m: main mass at rest, absorber at -F / k_a
  velocity: [0, 0]
simulation:
  duration: 200.0
  step: 0.02
  integrator: exact
sweep:
  reference: 1.0                   # ratio = omega / (main mass's own 1 rad/s)
  ratio: {start: 0.5, stop: 1.5, points: 1000, spacing: linear}

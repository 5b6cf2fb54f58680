# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Quarter car over a speed bump at 30 km/h: body, suspension travel and tyre"
# A quarter car, parameters derived here within the ranges of Gillespie, "Fundamentals of
# Vehicle Dynamics" (SAE, 1992, ch. 5: ride frequency 1-1.5 Hz, wheel hop 10-12 Hz):
#   unsprung mass m_u = 40 kg on the tyre spring k_t = 180 kN/m (no tyre damping),
#   sprung (body) mass m_s = 300 kg on the suspension k_s = 20 kN/m, c_s = 1.5 kN s/m.
# Undamped natural frequencies: 1.23 Hz (body bounce) and 11.26 Hz (wheel hop).
# Road: a half-sine bump 0.5 m long and 50 mm high taken at 30 km/h (8.33 m/s): it lasts
# 0.5 / 8.33 = 0.06 s. With x measured from static equilibrium and the road height y(t)
# acting through the tyre only, the road is the force k_t y(t) on the wheel: a half-sine
# pulse of k_t x 0.05 m = 9,000 N over 0.06 s. Suspension travel is x2 - x1; tyre
# deflection is x1 - y(t) (y = 0 once the wheel is past the bump).
system:
  chain:                       # road (wall) - k_t - wheel - k_s, c_s - body (free)
    masses: [40.0, 300.0]
    springs: [180000.0, 20000.0]
    dampers: [0.0, 1500.0]
forcing:
  type: pulse
  shape: half-sine
  amplitude: [9000.0, 0.0]     # N: k_t times the bump height, on the wheel
  duration: 0.06               # s
  start: 0.02                  # s
initial:
  displacement: [0, 0]
  velocity: [0, 0]
simulation:
  duration: 3.0                # s: the body's bounce has died out
  step: 0.001                  # s: 89 steps per wheel-hop period, 60 over the bump
  integrator: rk4

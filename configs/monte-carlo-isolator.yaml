# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Monte Carlo: a vibration isolator of uncertain stiffness and damping, 2,000 members"
# A 10 kg machine on an isolator whose stiffness is lognormal about 40 kN/m (sigma 0.1,
# about 10 % scatter) and whose damping is normal about 50 N s/m (std 5), driven by a 100 N
# harmonic force swept over 10 to 150 rad/s. Each member's peak |X| and the frequency of
# that peak are recorded, not its curves. The nominal member's resonance is
# sqrt(k / m) sqrt(1 - 2 zeta^2) = 63.2 rad/s (zeta = c / (2 sqrt(k m)) = 0.0395).
system:
  mass: 10.0          # kg
  stiffness: 40000.0  # N/m, the nominal member (its sweep and modes are written too)
  damping: 50.0       # N s/m
forcing:
  amplitude: 100.0    # N
sweep:
  frequency: {start: 10.0, stop: 150.0, points: 400, spacing: linear}   # rad/s
study:
  sample:
    count: 2000
    seed: 1
    vary:
      system.stiffness: {lognormal: {median: 40000.0, sigma: 0.1}}
      system.damping: {normal: {mean: 50.0, std: 5.0}}
  metrics: [peak_amplitude, resonance_frequency]

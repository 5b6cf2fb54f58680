# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Dynamic amplification |X| k / F against frequency ratio, for seven damping ratios"
# The textbook family: with m = 1 kg, k = 1 N/m and F = 1 N the amplitude in metres is the
# amplification factor 1 / sqrt((1 - r^2)^2 + (2 zeta r)^2), and the phase is
# -atan2(2 zeta r, 1 - r^2). zeta = 0 is infinite at r = 1; zeta = 0.707 has no peak at all.
system:
  natural_frequency: 1.0     # rad/s, mass 1 kg
  damping_ratio: 0.1
forcing:
  amplitude: 1.0             # N
sweep:
  ratio: {start: 0.0, stop: 3.0, points: 601, spacing: linear}
study:
  vary:
    system.damping_ratio: [0.0, 0.1, 0.2, 0.3, 0.5, 0.707, 1.0]

# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Machine isolation: the force an unbalanced pump puts into the floor, against speed"
# A motor-pump set on an inertia block, 250 kg in all, on elastomer mounts tuned to 5 Hz
# (omega_n = 10 pi = 31.416 rad/s: k = m omega_n^2 = 246,740.11 N/m); parameters chosen for
# this example. It runs at 1,480 rpm (a 4-pole motor on 50 Hz mains: 154.99 rad/s, r = 4.93).
# Its 50 kg rotor is balanced to grade G 6.3 (ISO 21940-11, formerly ISO 1940-1, the grade
# for pump impellers and motor armatures): residual e = 6.3 mm/s / omega = 40.6 um, so
# m_e = 50 kg x 40.6 um = 2.0325e-3 kg m, and F = m_e omega^2 = 48.8 N at speed.
# The floor carries F_T = |k + i omega c| |X| = F T(r, zeta) with
#   T = sqrt(1 + (2 zeta r)^2) / sqrt((1 - r^2)^2 + (2 zeta r)^2),
# which is 1 at r = sqrt(2) for every zeta: the mounts isolate (T < 1) only above
# sqrt(2) omega_n, and there more damping transmits MORE (2 zeta r grows in the numerator):
# at 1,480 rpm T = 0.048 with zeta = 0.05 but 0.211 with zeta = 0.5. Below sqrt(2) damping
# helps: it holds down the resonance the machine passes through as it runs up.
system:
  mass: 250.0                        # kg
  natural_frequency: 31.41592653589793   # rad/s (5 Hz) on the mounts
  damping_ratio: 0.05
forcing:
  type: unbalance
  mass_eccentricity: 2.0324516381e-3  # kg m
  frequency_hz: 24.666666666666668    # 1,480 rpm; a sweep grows the speed instead
sweep:
  ratio: {start: 0.0, stop: 6.0, points: 601, spacing: linear}
study:
  vary:
    system.damping_ratio: [0.05, 0.1, 0.2, 0.5]

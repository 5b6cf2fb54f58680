# yaml-language-server: $schema=../schema/springmass.schema.json
# A 3-storey shear building under a ground-acceleration record, and the record's spectrum.
#
# Parameters, derived (not taken from one source): storey height 3.5 m (10.5 m in all);
# floor mass 2.0e+5 kg (a 400 m^2 floor at 5 kN/m^2 of weight, 2,000 kN / 9.81 m/s^2);
# uniform storey stiffness 2.2e+8 N/m, chosen for a fundamental period T1 = 0.43 s, near the
# approximate period of a 10.5 m concrete moment frame, Ta = Ct hn^x = 0.0466 x 10.5^0.9
# = 0.39 s (ASCE 7-16, eq. 12.8-7); 5 % damping in every mode (the ratio of design spectra).
# Periods: 0.43, 0.15 and 0.11 s; the step gives 21 steps per period of the highest mode.
#
# The ground motion is synthetic (no recorded motion is shipped): records/synthetic-
# ground-motion.csv, springmass.records.synthetic_ground_motion with its defaults (4,000
# samples at 0.01 s, seed 20240611, PGA 3 m/s^2), written by bench/make_ground_motion.py.
#
# Outputs: timeseries.csv holds x1..x3, the floor displacements RELATIVE to the ground
# (z = x - y), so the interstorey drifts are differences of columns: x1 (first storey),
# x2 - x1 and x3 - x2 [m]; a1_abs..a3_abs are the absolute floor accelerations [m/s^2].
# spectrum.csv is the record's response spectrum (Sd, Sv, Sa, PSV, PSA).
title: "3-storey shear building, synthetic earthquake (PGA 3 m/s^2)"
system:
  mass: [[2.0e+5, 0, 0], [0, 2.0e+5, 0], [0, 0, 2.0e+5]]             # kg, floors 1..3
  stiffness:                                                       # N/m, shear storeys
    - [4.4e+8, -2.2e+8, 0]
    - [-2.2e+8, 4.4e+8, -2.2e+8]
    - [0, -2.2e+8, 2.2e+8]
  damping: {modal: 0.05}
base:
  acceleration: {type: table, file: records/synthetic-ground-motion.csv}
  # influence: [1, 1, 1]   # the default: the ground moves every floor rigidly
simulation:
  duration: 40.0          # s: the record's length (4,000 samples at 0.01 s)
  step: 0.005
  integrator: newmark
spectrum:
  periods: {start: 0.05, stop: 4.0, points: 200, spacing: log}   # s
  damping_ratios: [0.02, 0.05]

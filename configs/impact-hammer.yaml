# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Impact hammer: a 1 ms half-sine tap on the top of a 2-storey frame rings both modes (9.8 and 25.8 Hz)"
# A 2-DOF shear frame, parameters derived here (no published source): two 2 kg floors on
# storey springs of 20 kN/m, so omega = sqrt(k/m) (3 -+ sqrt 5)^(1/2) / sqrt 2 =
# 61.80 and 161.80 rad/s (9.84 and 25.75 Hz), 2 % damping in each mode. The hammer strikes
# the top floor with a 1 ms half-sine of 200 N peak (impulse 2/pi x 200 N x 1 ms =
# 0.127 N s): its spectrum is flat within 1 % up to about 100 Hz and first vanishes at
# 1.5 kHz: both modes see nearly the same force spectrum, the reason impact tests use
# short, hard tips. The step resolves the pulse (pi / 1 ms = 3142 rad/s, 20 steps per
# period), and the exact reference integrates the half-sine exactly.
system:
  mass: [[2, 0], [0, 2]]                      # kg: floor 1, floor 2
  stiffness: [[40000, -20000], [-20000, 20000]]  # N/m: ground - k1 - floor 1 - k2 - floor 2
  damping: {modal: 0.02}                     # 2 % in both modes
forcing:
  type: pulse
  shape: half-sine
  amplitude: [0, 200]                         # N: on the top floor
  duration: 0.001                             # s
  start: 0.0                                  # s
initial:
  displacement: [0, 0]
  velocity: [0, 0]
simulation:
  duration: 8.0                               # s: the lower mode decays by e^-10 (no leakage)
  step: 0.0001                                # s
  integrator: rk4

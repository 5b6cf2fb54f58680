# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Quarter car ride: body transmissibility from road to body, body bounce and wheel hop"
# The quarter car of quarter-car-bump.yaml (see there for the parameters and their source).
# A road of height Y cos(omega t) acts on the wheel as the force k_t Y cos(omega t); with
# amplitude k_t x 1 m the sweep's amplitudes are |X / Y| per metre of road: DOF 2's is the
# body's transmissibility, with its two peaks near 1.23 Hz (body) and 11.26 Hz (wheel hop).
system:
  chain:
    masses: [40.0, 300.0]
    springs: [180000.0, 20000.0]
    dampers: [0.0, 1500.0]
forcing:
  amplitude: [180000.0, 0.0]   # N per metre of road height: k_t x 1 m on the wheel
initial:
  displacement: [0, 0]
sweep:
  reference: 7.7407            # rad/s: the body's 1.232 Hz
  ratio: {start: 0.2, stop: 15.0, points: 2000, spacing: log}

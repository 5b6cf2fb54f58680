# yaml-language-server: $schema=../schema/springmass.schema.json
title: "A 720-DOF lattice beam from an FE export, swept and run by superposing its lowest 20 modes"
# configs/model/fe-lattice-* are written by bench/make_fe_model.py: 80 x 3 x 3 masses of
# 0.5 kg, 2,000 N/m springs, one face on the wall. 720 DOF is above the dense limit of 100:
# the model stays sparse, its sweep names its method and its time run its modes.
system:
  mass: {file: model/fe-lattice-M.mtx}        # kg
  stiffness: {file: model/fe-lattice-K.mtx}   # N/m
  damping: {rayleigh: {alpha: 0.05, beta: 0.0002}}  # C = alpha M + beta K
forcing:
  amplitude: {file: model/fe-lattice-F.npz}   # N: 1/9 N on each mass of the free end's face
  frequency_hz: 0.5   # of the time run (the sweep applies the vector at every frequency)
  phase: -90          # degrees: F sin(omega t), from zero, so the truncated modes stay quiet
sweep:
  frequency_hz: {start: 0.1, stop: 6.0, points: 400}
  method: modal    # superposition of the lowest 20 modes (up to 7.5 Hz); summary.json
  modes: 20        # states the truncation error (static compliance captured, residual)
  dofs: [1, 360, 720]   # the CSV's and the resonance search's DOFs: wall end, middle, tip
simulation:
  duration: 10.0
  step: 0.01
  modes: 20        # each mode solved exactly from rest; summary.json's truncation states
  dofs: [1, 360, 720]   # the error: no full 720-DOF solution exists to compare against

# yaml-language-server: $schema=../schema/springmass.schema.json
title: "A lattice beam from an FE export: 48 DOF, M and K read from Matrix Market files"
# configs/model/*.mtx are written by bench/make_fe_model.py (12 x 2 x 2 masses of 0.5 kg,
# 2,000 N/m springs, one face on the wall); paths are relative to this file.
system:
  mass: {file: model/fe-beam-M.mtx}        # kg
  stiffness: {file: model/fe-beam-K.mtx}   # N/m
  damping: {rayleigh: {alpha: 0.5, beta: 0.0002}}  # C = alpha M + beta K
forcing:
  # 1 N on the last mass of the free end (DOF 48)
  amplitude: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
              0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]
  frequency_ratio: 1.0
initial:
  displacement: [0]
  velocity: [0]
simulation:
  duration: 4.5
  step: 0.0015
  modes: 12        # mode superposition of the lowest 12 of 48 modes, each solved exactly;
                   # max_error in summary.json is their truncation error
sweep:
  frequency_hz: {start: 0.5, stop: 25.0, points: 300}

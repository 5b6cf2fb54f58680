"""How ``summary.json`` states a load: its type and parameters in SI units."""

from __future__ import annotations

import numpy as np


def load_entry(force, typed: bool = False):
    """The ``forcing`` entry of ``summary.json``: a HarmonicForce as today (``amplitude``
    [N], ``omega`` [rad/s], ``phase_rad``; with ``type`` when ``typed``), a load of
    :mod:`springmass.loads` as its ``type`` and parameters (SI: N, s, rad/s, N s; a table
    by its samples, time range and peak per DOF), a sum as the list of its loads; ``None``
    for free vibration."""
    from .. import loads
    from ..system import HarmonicForce

    if force is None:
        return None
    if isinstance(force, HarmonicForce):
        entry = {"amplitude": force.amplitude, "omega": force.omega, "phase_rad": force.phase}
        return {"type": "harmonic", **entry} if typed else entry
    if isinstance(force, loads.LoadSum):
        return [load_entry(load, typed=True) for load in force.loads]
    if isinstance(force, loads.Table):
        return {
            "type": "table",
            "samples": int(force.time.size),
            "start": float(force.time[0]),
            "stop": float(force.time[-1]),
            "peak": np.max(np.abs(force.values), axis=0),
        }
    if isinstance(force, loads.Unbalance):
        return {
            "type": "unbalance",
            "mass_eccentricity": force.mass_eccentricity,
            "omega": force.omega,
            "phase_rad": force.phase,
            "direction": force.direction,
            "amplitude": force.as_harmonic().amplitude,
        }
    keys = {
        loads.Step: ("amplitude", "start"),
        loads.Ramp: ("amplitude", "start", "rise_time"),
        loads.Pulse: ("shape", "amplitude", "duration", "start"),
        loads.Impulse: ("magnitude", "at"),
        loads.Chirp: (
            "amplitude",
            "start_frequency",
            "stop_frequency",
            "sweep_duration",
            "spacing",
        ),
    }[type(force)]
    return {"type": type(force).__name__.lower(), **{k: getattr(force, k) for k in keys}}

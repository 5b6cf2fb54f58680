"""The ``base`` key of ``summary.json``: a base-excited run's ground motion."""

from __future__ import annotations

import numpy as np

from ..scenario import Scenario


def base_summary(scenario: Scenario) -> dict:
    """The ``base`` key: the ground motion, its influence vector and what the states mean."""
    from ..loads import Table, TableRate
    from ..system import HarmonicForce

    base, spec = scenario.case.base, scenario.base
    ground = base.ground_acceleration
    document = {
        "given_as": spec.kind,
        "form": spec.motion.type,
        "influence": base.influence,
        "states": "relative to the ground: z = x - r y; a_abs = -M^-1 (C z' + K z)",
    }
    if isinstance(ground, TableRate):  # a velocity or displacement record
        document["file"] = spec.motion.file
        document["samples"] = int(ground.table.time.size)
        peak = {"velocity": "peak_ground_velocity", "displacement": "peak_ground_displacement"}
        document[peak[spec.kind]] = float(np.max(np.abs(ground.table.values)))
    elif isinstance(ground, Table):
        document["file"] = spec.motion.file
        document["samples"] = int(ground.time.size)
        document["peak_ground_acceleration"] = float(np.max(np.abs(ground.values)))
    elif isinstance(ground, HarmonicForce):
        document["omega"] = ground.omega
        document["acceleration_amplitude"] = float(abs(ground.amplitude[0]))
    else:  # a load shape of acceleration [m/s^2]: its parameters, as forcing: lists them
        from .load_entry import load_entry

        document["acceleration"] = load_entry(ground)
    if scenario.case.applied is not None:  # forcing: beside the ground pushes the masses too
        document["states"] = "relative to the ground: z = x - r y; a_abs = M^-1 (f - C z' - K z)"
    return document

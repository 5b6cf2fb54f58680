"""The fastest angular frequency a load drives, for the step a run needs to resolve it."""

from __future__ import annotations

import numpy as np

from ..system import HarmonicForce
from .base import Load
from .harmonic import Chirp, Unbalance
from .shapes import Pulse
from .sum import LoadSum


def load_frequency(force: HarmonicForce | Load | None) -> float:
    """The fastest angular frequency [rad/s] a load has, for :func:`coarse_step_warning`:
    a harmonic's or an unbalance's ``omega``, a chirp's highest, ``pi / duration`` for a
    pulse (a half-sine's own; a rectangular or triangular pulse is at least as fast), the
    largest of a sum's; 0 for loads without one (step, ramp, impulse, table, none)."""
    if isinstance(force, (HarmonicForce, Unbalance)):
        return force.omega
    if isinstance(force, Chirp):
        return max(force.start_frequency, force.stop_frequency)
    if isinstance(force, Pulse):
        return np.pi / force.duration
    if isinstance(force, LoadSum):
        return max(load_frequency(load) for load in force.loads)
    return 0.0

"""Force histories ``f(t)`` [N] beyond the harmonic one: step, ramp, pulse, impulse, chirp,
recorded table, rotating unbalance, and their sum.

Every load is a frozen dataclass that checks itself (``ValueError`` naming the parameter)
and offers ``load(t)`` (shape (n,) or (k, n), the right limit at a jump),
``load.left_limit(t)``, ``load.n_dof``, ``load.breakpoints()``, ``load.impulses()`` and,
for all but the chirp, ``load.pieces(t0, t1)``, the exact description the matrix-exponential
reference integrates. :class:`~springmass.system.HarmonicForce` stays the harmonic load.

Pure core: numpy only.
"""

from __future__ import annotations

from .base import HarmonicTerm, Load, Pieces
from .frequency import load_frequency
from .harmonic import Chirp, Unbalance
from .shapes import Impulse, Pulse, Ramp, Step
from .sum import LoadSum
from .table import Table, TableRate

__all__ = [
    "Chirp",
    "HarmonicTerm",
    "Impulse",
    "Load",
    "LoadSum",
    "Pieces",
    "Pulse",
    "Ramp",
    "Step",
    "Table",
    "TableRate",
    "Unbalance",
    "load_frequency",
]

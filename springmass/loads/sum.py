"""The sum of several loads, with their breakpoints and impulses merged.

Pure core: numpy only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..system import HarmonicForce
from .base import Load, Pieces, evaluate, harmonic_pieces


@dataclass(frozen=True, eq=False)
class LoadSum(Load):
    """``f(t) = sum of loads[i](t)``.

    Parameters
    ----------
    loads : sequence of Load or HarmonicForce
        At least one; all with the same number of DOF. A HarmonicForce is a smooth term
        (no breakpoints, no impulses).
    """

    loads: tuple[Load | HarmonicForce, ...]

    def __post_init__(self):
        if isinstance(self.loads, (Load, HarmonicForce)):
            raise ValueError("`loads` must be a sequence of loads; got a single load")
        loads = tuple(self.loads)
        if not loads:
            raise ValueError("`loads` must hold at least one load")
        for i, load in enumerate(loads):
            if not isinstance(load, (Load, HarmonicForce)):
                raise ValueError(
                    f"`loads[{i}]` must be a Load or a HarmonicForce; got {type(load).__name__}"
                )
        sizes = [_n_dof(load) for load in loads]
        if len(set(sizes)) > 1:
            raise ValueError(
                f"`loads` must all have the same number of DOF; got {', '.join(map(str, sizes))}"
            )
        object.__setattr__(self, "loads", loads)

    @property
    def n_dof(self) -> int:
        return _n_dof(self.loads[0])

    def _evaluate(self, t, right):
        return sum(evaluate(load, t, right) for load in self.loads)

    def breakpoints(self) -> np.ndarray:
        parts = [load.breakpoints() for load in self.loads if isinstance(load, Load)]
        return np.unique(np.concatenate([np.empty(0), *parts]))

    def impulses(self) -> tuple[tuple[float, np.ndarray], ...]:
        found = [i for load in self.loads if isinstance(load, Load) for i in load.impulses()]
        return tuple(sorted(found, key=lambda impulse: impulse[0]))

    def pieces(self, t0: ArrayLike, t1: ArrayLike) -> Pieces:
        t0, t1 = np.atleast_1d(np.asarray(t0, float)), np.atleast_1d(np.asarray(t1, float))
        parts = [
            harmonic_pieces(load, t0) if isinstance(load, HarmonicForce) else load.pieces(t0, t1)
            for load in self.loads
        ]
        return Pieces(
            sum(p.start for p in parts),
            sum(p.end for p in parts),
            tuple(term for p in parts for term in p.harmonics),
        )


def _n_dof(load: Load | HarmonicForce) -> int:
    return load.amplitude.size if isinstance(load, HarmonicForce) else load.n_dof

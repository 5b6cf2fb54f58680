"""How the engines meet a general load (issue 11): its column form, its impulses on a step
grid, and whether it has an exact reference.

A *load* follows the load protocol of ``springmass.loads``: ``load(t)`` gives shape (n,)
for a scalar ``t`` and (k, n) for ``t`` of shape (k,) [N] (the right limit at a jump), with
``load.n_dof``, ``load.breakpoints()`` [s] and ``load.impulses()`` (``(time [s], vector (n,)
[N s])`` pairs). A :class:`~springmass.system.HarmonicForce` is not a general load here: every
engine keeps its own path for it, so that its numbers stay what they were.

Ideal impulses are velocity jumps ``v -> v + M^-1 J``; a state at the time of an impulse is
the state just after it (the right limit, as for the load's value at a jump).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from ..system import HarmonicForce, LinearSystem

#: An impulse within this many steps of a grid time is taken to be on it (as a duration
#: within it of whole steps counts as whole in ``simulation.output_grid``).
GRID_TOLERANCE = 1e-9


class Load(Protocol):
    """The load protocol (``springmass.loads``), as the engines use it."""

    n_dof: int

    def __call__(self, t) -> np.ndarray: ...

    def breakpoints(self) -> np.ndarray: ...

    def impulses(self) -> tuple[tuple[float, np.ndarray], ...]: ...


def is_general_load(force) -> bool:
    """Whether ``force`` is a load of the protocol rather than ``None`` or a HarmonicForce."""
    return force is not None and not isinstance(force, HarmonicForce)


def is_load(force) -> bool:
    """Whether ``force`` offers the load protocol: callable, ``n_dof``, ``breakpoints()``
    and ``impulses()``."""
    return (
        callable(force)
        and hasattr(force, "n_dof")
        and callable(getattr(force, "breakpoints", None))
        and callable(getattr(force, "impulses", None))
    )


class StepLoad:
    """``load`` as the force callable of a ``LinearProblem``, ``f(t)`` of shape (n, 1) [N],
    inside the step that starts at :attr:`start` [s]: the value after a jump at the step's
    start, the value before one at any later time, so that a jump on a grid time belongs to
    the step it starts (the step that ends there sees the load as it was)."""

    def __init__(self, load):
        self.load = load
        self.before = getattr(load, "left_limit", load)
        self.start = 0.0

    def __call__(self, t: float) -> np.ndarray:
        value = self.load(t) if t <= self.start else self.before(t)
        return np.asarray(value, dtype=float).reshape(-1, 1)


def load_column(load) -> StepLoad:
    """``load`` as the force callable of a ``LinearProblem`` (see :class:`StepLoad`)."""
    return StepLoad(load)


def state_impulses(system: LinearSystem, load) -> tuple[np.ndarray, np.ndarray]:
    """The impulses of ``load`` as state jumps: times, shape (q,) [s], sorted, and jumps
    ``[0; M^-1 J]``, shape (2n, q) [m, m/s]; impulses at the same time are summed."""
    pairs = load.impulses()
    if not pairs:
        return np.empty(0), np.empty((2 * system.n_dof, 0))
    _, B = system.state_matrices()
    times = np.array([float(at) for at, _ in pairs])
    J = np.column_stack([np.asarray(j, dtype=float).reshape(-1) for _, j in pairs])
    unique, which = np.unique(times, return_inverse=True)
    summed = np.zeros((J.shape[0], unique.size))
    np.add.at(summed.T, which, J.T)
    return unique, B @ summed


#: Most impulses off the step grid warned of one by one; more are told in one line.
MAX_IMPULSE_LINES = 3


@dataclass(frozen=True)
class GridImpulses:
    """A load's impulses as a fixed-step method meets them: on the step grid.

    An impulse at ``at`` is applied at the first grid time ``t_j >= at`` (an ``at`` within
    :data:`GRID_TOLERANCE` steps of a grid time is on it); the state reported at ``t_j`` is
    the state just after it. An impulse off the grid is therefore late by less than a
    step, and a warning says so; impulses before ``t_0 = 0`` or after the last time are
    not part of the run.

    Attributes
    ----------
    index : ndarray of int, shape (q,)
        Grid indices ``j`` at which a jump applies, increasing, unique.
    jump : ndarray, shape (2n, q)
        The state jump ``[0; M^-1 J]`` at each [m, m/s].
    warnings : tuple of str
        One line per impulse moved to the next grid time.
    """

    index: np.ndarray
    jump: np.ndarray
    warnings: tuple[str, ...] = ()

    def by_index(self) -> dict[int, np.ndarray]:
        """``{j: jump}`` with each jump a column, shape (2n, 1)."""
        return {int(j): self.jump[:, i, None] for i, j in enumerate(self.index)}


def grid_impulses(system: LinearSystem, load, h: float, n_steps: int) -> GridImpulses:
    """The impulses of ``load`` on the grid ``t_j = j h``, ``j = 0..n_steps`` (see
    :class:`GridImpulses`)."""
    times, jumps = state_impulses(system, load)
    position = times / h
    nearest = np.round(position)
    on_grid = np.abs(position - nearest) <= GRID_TOLERANCE
    index = np.where(on_grid, nearest, np.ceil(position)).astype(np.int64)
    keep = (times >= 0.0) & (times <= n_steps * h)  # as the exact reference: t_0 = 0
    late = [(at, j) for at, j, exact in zip(times[keep], index[keep], on_grid[keep]) if not exact]
    if len(late) > MAX_IMPULSE_LINES:  # a train of them (a ground displacement record): one line
        warnings = (
            f"{len(late)} impulses are not on the step grid (step {h:g} s; the first at "
            f"t = {late[0][0]:g} s): a fixed-step method applies each at the next step; "
            "give the record at the step's times to apply them on time",
        )
    else:
        warnings = tuple(
            f"the impulse at t = {at:g} s is not on the step grid (step {h:g} s): a fixed-step "
            f"method applies it at the next step, t = {j * h:g} s"
            for at, j in late
        )
    index, jumps = index[keep], jumps[:, keep]
    unique, which = np.unique(index, return_inverse=True)
    summed = np.zeros((jumps.shape[0], unique.size))
    np.add.at(summed.T, which, jumps.T)
    return GridImpulses(unique, summed, warnings)

"""The tasks that locate peaks, notches, half-power points and zeros on the exact response.

Each task is a small record (a bracket on one DOF and what is sought in it); an
:class:`Objective` evaluates the real function of ``X_j(omega)`` of many tasks at once, for
the batched finders of :mod:`springmass.frequency.finders`.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np


class Goal(IntEnum):
    """What a task seeks on ``X_j(omega)``, and so which function of it is evaluated."""

    PEAK = 0  #: minimum of ``1 / |X_j|^2``
    NOTCH = 1  #: minimum of ``|X_j|^2``
    LEVEL = 2  #: root of ``|X_j|^2 - level^2`` (a half-power point)
    ZERO = 3  #: root of ``Re(X_j rot)`` (a zero of the undamped response)
    #: root of ``sqrt(1 / |X_j|^2 - 1 / level^2) - 1 / level``, ``level`` the peak's
    #: amplitude: the half-power point again, of a function linear across a lone mode's
    #: peak (``1 / |X|^2`` is a parabola in omega there), so that few steps find it
    HALF_POWER = 4


@dataclass(frozen=True)
class MinimumTask:
    """A minimum sought on ``[lo, hi]`` [rad/s] from ``start``, whose value is no greater
    than at the ends; ``dof`` is a column index (from 0); ``sampled`` are the amplitudes
    ``|X_j|`` [m] sampled at ``lo``, ``start`` and ``hi``."""

    dof: int
    lo: float
    hi: float
    start: float
    goal: Goal
    sampled: tuple[float, float, float] = (np.nan, np.nan, np.nan)

    def sampled_values(self) -> tuple[float, float, float]:
        """The task's function (see :class:`Objective`) at ``lo``, ``start`` and ``hi``."""
        a = np.array(self.sampled)
        return tuple(a**-2 if self.goal == Goal.PEAK else a * a)


@dataclass(frozen=True)
class RootTask:
    """A sign change of the task's function on ``[lo, hi]`` [rad/s]; ``level`` [m] is the
    amplitude a :attr:`Goal.LEVEL` task crosses (the peak's, for :attr:`Goal.HALF_POWER`);
    ``sampled`` are the amplitudes ``|X_j|`` [m] sampled at ``lo`` and ``hi``."""

    dof: int
    lo: float
    hi: float
    goal: Goal
    level: float = 0.0
    sampled: tuple[float, float] = (np.nan, np.nan)

    def sampled_values(self) -> tuple[float, float]:
        """A :attr:`Goal.HALF_POWER` task's function at ``lo`` and ``hi``."""
        return tuple(half_power_value(np.square(self.sampled), self.level))


def half_power_value(a2, level):
    """The :attr:`Goal.HALF_POWER` function of ``|X_j|^2 = a2`` [m^2] for a peak of
    amplitude ``level`` [m]: zero at its half-power points, ``-1 / level`` at the peak."""
    return np.sqrt(np.maximum(1.0 / a2 - level**-2, 0.0)) - 1.0 / level  # rounding: >= 0


class Objective:
    """Batched real functions of ``X_j(omega)``, one per task, by :class:`Goal`.

    ``PEAK``: ``1 / |X_j|^2`` (minimised at a peak; exactly quadratic in ``omega^2`` for one
    DOF, so parabolic steps converge at once); ``NOTCH``: ``|X_j|^2``;
    ``LEVEL``: ``|X_j|^2 - level^2``; ``ZERO``: ``Re(X_j rot)``, where
    ``rot`` turns the load's phase to 0 (the response is then real for ``C = 0``).
    """

    def __init__(self, engine, rot: complex, tasks):
        self.engine, self.rot = engine, rot
        self.dofs = np.array([t.dof for t in tasks], dtype=int)
        self.goals = np.array([t.goal for t in tasks], dtype=int)
        self.level = np.array([getattr(t, "level", 0.0) for t in tasks], dtype=float)

    def __call__(self, omega: np.ndarray, tasks: np.ndarray | None = None) -> np.ndarray:
        """Values at ``omega[i]`` for task ``tasks[i]`` (all tasks when ``tasks`` is None)."""
        if tasks is None:
            tasks = np.arange(self.dofs.size)
        x = self.engine.entries(omega, self.dofs[tasks])
        goals, level = self.goals[tasks], self.level[tasks]
        with np.errstate(all="ignore"):
            a2 = x.real**2 + x.imag**2
            re = (x * self.rot).real
            value = np.select(
                [goals == Goal.PEAK, goals == Goal.NOTCH, goals == Goal.LEVEL, goals == Goal.ZERO],
                [1.0 / a2, a2, a2 - level**2, re],
                default=half_power_value(a2, level),
            )
        return np.where(np.isfinite(x), value, np.inf)  # a singular point is never a best

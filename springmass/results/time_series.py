"""A time simulation's result: the method's states beside the exact ones.

Axis order, for all time results: ``[initial_state, time, dof]``. Units are SI:
time [s], displacement [m], velocity [m/s], energy [J].
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from ..loads import Load
from ..system import HarmonicForce, LinearSystem
from .modes import ModalResult


@dataclass(frozen=True, eq=False)
class TimeSeries:
    """A simulated run of one system from one or more initial states.

    Attributes
    ----------
    system : LinearSystem
    force : HarmonicForce, Load or None
        The load (:mod:`springmass.loads`); ``None`` for free vibration.
    modes : ModalResult
    integrator : str
        Registry name of the method that produced ``x`` and ``v``.
    step : float
        Output (and fixed-method) step [s].
    t : ndarray, shape (k,)
        Output times ``t_j = j * step`` [s].
    x, v : ndarray, shape (m, k, n)
        Displacement [m] and velocity [m/s] for ``m`` initial states, ``k`` times, ``n`` DOF.
    x_exact, v_exact : ndarray, shape (m, k, n)
        The reference solution on the same grid (the matrix exponential; see
        ``reference_kind``).
    evaluations : int
        Force (right-hand-side) evaluations spent by the method over all initial states.
    warnings : tuple of str
        Things the user should know about this run (a truncated duration, a coarse step).
    reference_kind : str
        ``"exact"`` (the matrix exponential, for every load but a chirp) or ``"adaptive"``
        (a tight adaptive solve): what ``x_exact`` and :attr:`max_error` are measured against.
    nonlinear : springmass.nonlinear.NonlinearForces or None
        The run's nonlinear forces; their stored energy is part of :attr:`energy`.
    """

    system: LinearSystem
    force: HarmonicForce | Load | None
    modes: ModalResult
    integrator: str
    step: float
    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    x_exact: np.ndarray
    v_exact: np.ndarray
    evaluations: int
    warnings: tuple[str, ...] = field(default=())
    reference_kind: str = "exact"
    nonlinear: object = None

    @property
    def steps(self) -> int:
        """Number of steps from the first output time to the last."""
        return self.t.size - 1

    @property
    def n_dof(self) -> int:
        return self.x.shape[2]

    @property
    def n_initial(self) -> int:
        return self.x.shape[0]

    @property
    def error(self) -> np.ndarray:
        """Displacement error ``x - x_exact`` [m], shape (m, k, n)."""
        return self.x - self.x_exact

    @cached_property
    def max_error(self) -> float:
        """Largest absolute displacement error [m] over every time, DOF and initial state.

        Computed once per result. ``nan`` states (after an adaptive solver gave up, see
        :attr:`warnings`) are left out; ``nan`` only when no state was solved at all.
        """
        if self.integrator == "exact":
            return 0.0
        error = self.error
        np.abs(error, out=error)  # one temporary, not two: this runs on every result
        largest = float(np.max(error))
        if np.isnan(largest):  # some states unsolved (nan): the largest over the rest
            largest = float(np.nanmax(error)) if np.any(np.isfinite(error)) else float("nan")
        return largest

    @property
    def energy(self) -> np.ndarray:
        """Mechanical energy ``(v'Mv + x'Kx)/2`` (plus the nonlinear springs' and stops'
        stored energy) [J] of the numerical solution, shape (m, k)."""
        return self._energy(self.x, self.v)

    def _energy(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        energy = self.system.energy(x, v)
        return energy if self.nonlinear is None else energy + self.nonlinear.potential(x)

    @property
    def energy_exact(self) -> np.ndarray:
        """Mechanical energy [J] of the exact solution, shape (m, k)."""
        return self._energy(self.x_exact, self.v_exact)

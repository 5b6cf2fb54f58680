"""Integrators side by side: one method's runs, and every method's for one problem."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..system import HarmonicForce, LinearSystem
from .time_series import TimeSeries


@dataclass(frozen=True)
class OrderFit:
    """A least-squares line ``log(error) = log(constant) + order * log(step)``.

    Attributes
    ----------
    order : float or None
        The slope; ``None`` when fewer than two points are usable.
    constant : float
        ``error ~ constant * step**order`` [m / s**order] (``nan`` without a fit).
    used : tuple of bool
        Which points entered the fit: finite errors above the rounding floor and below the
        solution's own size (an error as large as the motion is no asymptotic behaviour).
    """

    order: float | None
    constant: float
    used: tuple[bool, ...]


@dataclass(frozen=True, eq=False)
class MethodResult:
    """One method's runs.

    Attributes
    ----------
    name : str
        Registry name.
    stepping : str
        ``"fixed"`` or ``"adaptive"``.
    expected_order : int or None
        The registry's order (``None`` for ``lsoda``).
    order_label : str
        The order as the registry prints it (``"5(4)"``).
    steps : ndarray, shape (k,)
        Fixed steps [s], coarsest first; empty for an adaptive method.
    rtols : ndarray, shape (k,)
        Relative tolerances, loosest first; empty for a fixed-step method.
    errors, times : ndarray, shape (k,)
        Max error [m] and best wall time [s] per step (or tolerance); ``inf`` and ``nan``
        where the run diverged.
    evaluations : ndarray of int, shape (k,)
        Right-hand-side evaluations per step (or tolerance), all initial states (-1: diverged).
    fit : OrderFit or None
        The convergence fit (fixed-step methods only).
    run : TimeSeries
        The run at the scenario's step (adaptive: at the scenario's ``rtol``).
    run_time : float
        Best wall time [s] of ``run``.
    run_loop_time : float
        Wall time [s] of ``run`` stepping one step at a time (see ``loop_times``).
    loop_times : ndarray, shape (k,)
        Wall time [s] per step (or tolerance) of the method stepping one step at a time, as
        scipy's solvers do: a fixed-step method's ``engine="loop"`` (timed over at most
        ``LOOP_TIMING_STEPS`` steps and scaled to the run), an adaptive method's (or a
        nonlinear run's) own ``times``; ``nan`` where the run diverged. ``times`` of a
        fixed-step method are its fast path, ``log2(N)`` products of the one-step map.
    """

    name: str
    stepping: str
    expected_order: int | None
    order_label: str
    steps: np.ndarray
    rtols: np.ndarray
    errors: np.ndarray
    times: np.ndarray
    evaluations: np.ndarray
    fit: OrderFit | None
    run: TimeSeries
    run_time: float
    run_loop_time: float
    loop_times: np.ndarray

    @property
    def fitted_order(self) -> float | None:
        return None if self.fit is None else self.fit.order

    @property
    def settings(self) -> np.ndarray:
        """``steps`` of a fixed-step method, ``rtols`` of an adaptive one."""
        return self.steps if self.stepping == "fixed" else self.rtols


@dataclass(frozen=True, eq=False)
class Comparison:
    """Every method's results for one system, duration and set of initial states.

    Attributes
    ----------
    system, force, duration, step, rtol, atol
        The problem and the scenario's own settings ([s]; tolerances [-] and [m]).
    steps : ndarray
        The fixed steps [s] run, coarsest first.
    rtols : ndarray
        The adaptive tolerances run, loosest first (``atol`` fixed).
    repeats : int
        Timed repeats per run (the best is kept).
    scale : float
        ``max |x_exact|`` [m] over the scenario's run: the size of the motion.
    methods : tuple of MethodResult
        In the order asked for.
    warnings : tuple of str
        Steps that do not divide the duration, runs that diverged.
    """

    system: LinearSystem
    force: HarmonicForce | None
    duration: float
    step: float
    rtol: float
    atol: float
    steps: np.ndarray
    rtols: np.ndarray
    repeats: int
    scale: float
    methods: tuple[MethodResult, ...]
    warnings: tuple[str, ...] = field(default=())

    def __getitem__(self, name: str) -> MethodResult:
        for m in self.methods:
            if m.name == name:
                return m
        raise KeyError(name)

    @property
    def undamped_free(self) -> bool:
        """No damping and no force: the energy is a constant of the exact motion."""
        return self.force is None and not np.any(self.system.C)

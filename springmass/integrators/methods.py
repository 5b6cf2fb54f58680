"""The three kinds of method behind one interface: ``method.integrate(problem) -> Trajectory``.

Like scipy's ``OdeSolver`` and diffrax's ``AbstractSolver``, every registry entry integrates
itself; callers never ask which kind it is to run it. The kinds are

- :class:`FixedStepMethod`: a step function, run as its one-step linear map (``"map"``) or
  step by step (``"loop"``);
- :class:`AdaptiveMethod`: one of scipy's ``OdeSolver`` classes;
- :class:`ExactMethod`: the matrix-exponential reference itself.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import ClassVar

import numpy as np

from ..system import HarmonicForce, LinearSystem
from .adaptive import integrate_adaptive
from .divergence import representable_until, step_until_overflow
from .exact import exact_trajectory
from .fixed_step import StepFunction, augment, integrate_loop, one_step_map, propagate


@dataclass(frozen=True, eq=False)
class InitialValueProblem:
    """What a method integrates: a system, its force, initial states and the output times.

    Attributes
    ----------
    system : LinearSystem
    force : HarmonicForce or None
        ``None`` for free vibration.
    y0 : ndarray, shape (2n, m)
        ``m`` initial states as columns ``[x0; v0]`` [m, m/s].
    t : ndarray, shape (k,)
        Output times ``t_k = k * step`` [s].
    step : float
        The output step [s] (a fixed-step method's step).
    """

    system: LinearSystem
    force: HarmonicForce | None
    y0: np.ndarray
    t: np.ndarray
    step: float

    @cached_property
    def reference(self) -> np.ndarray:
        """The exact states at ``t``, shape (2n, k, m): computed once, however often asked."""
        Y0 = augment(self.y0, self.force)
        n_steps = self.t.size - 1
        return exact_trajectory(self.system, self.force, Y0, self.step, n_steps)[: self.y0.shape[0]]


@dataclass(frozen=True, eq=False)
class Trajectory:
    """A method's answer to an :class:`InitialValueProblem`.

    Attributes
    ----------
    states : ndarray, shape (2n, k, m)
        (state, time, initial state); ``nan`` after the time an adaptive solver reached.
    evaluations : int
        Right-hand-side evaluations over all initial states.
    failures : tuple of str
        One message per initial state an adaptive solver gave up on.
    """

    states: np.ndarray
    evaluations: int
    failures: tuple[str, ...] = ()


class StateOverflow(ArithmeticError):
    """A fixed-step method's state (or its energy) overflowed after ``reached`` output times."""

    def __init__(self, reached: int):
        super().__init__(f"the state overflowed after {reached} output times")
        self.reached = reached


@dataclass(frozen=True)
class Method:
    """One entry of the registry.

    Attributes
    ----------
    name : str
        The key used in scenario files and on the command line.
    order : int or None
        Order of accuracy used for convergence checks (``None`` for ``lsoda`` and ``exact``).
    order_label : str
        The order as printed in the table (``"5(4)"`` for an embedded pair).
    kind : str
        ``"explicit"``, ``"semi-implicit"``, ``"implicit"``, ``"switching"`` or ``"closed form"``.
    symplectic : bool
        Whether the method preserves the symplectic form of an undamped system.
    description : str
        One line for the table.
    stepping : str
        ``"fixed"``, ``"adaptive"`` or ``"exact"``: the kind, for tables and figures.
    step_role : str
        What the output step is for, as a warning of a coarse step ends its advice.
    """

    name: str
    order: int | None
    order_label: str
    kind: str
    symplectic: bool
    description: str
    stepping: ClassVar[str]
    step_role: ClassVar[str] = "for the output (CSV, plots) to resolve the motion"

    def integrate(
        self,
        problem: InitialValueProblem,
        *,
        rtol: float,
        atol: float,
        max_evaluations: int,
        engine: str,
    ) -> Trajectory:
        """The states at ``problem.t`` from each initial state.

        ``rtol``, ``atol`` and ``max_evaluations`` steer an adaptive method, ``engine``
        (``"map"`` or ``"loop"``) a fixed-step one; each kind ignores the others.

        Raises
        ------
        StateOverflow
            A fixed-step method's state overflowed (an adaptive solver that gives up does
            not raise: its failure is in :attr:`Trajectory.failures`).
        """
        raise NotImplementedError


@dataclass(frozen=True)
class FixedStepMethod(Method):
    """A step function ``step(problem, t, y, h) -> y_next`` and its force evaluations per step."""

    step: StepFunction = None
    evaluations_per_step: int = 0
    stepping: ClassVar[str] = "fixed"
    step_role: ClassVar[str] = "for accurate results"  # the step is the method's own

    def integrate(
        self,
        problem: InitialValueProblem,
        *,
        rtol: float,
        atol: float,
        max_evaluations: int,
        engine: str,
    ) -> Trajectory:
        system, force, y0, h = problem.system, problem.force, problem.y0, problem.step
        n_steps = problem.t.size - 1
        if engine == "map":
            T = one_step_map(self.step, system, force, h)
            y = propagate(T, augment(y0, force), n_steps)[: y0.shape[0]]
            reached = representable_until(y, system)
            if reached < problem.t.size:
                step_until_overflow(self.step, system, force, y, max(reached - 1, 0), h)
                reached = representable_until(y, system)
        else:
            y = integrate_loop(self.step, system, force, y0, h, n_steps)[0]
            reached = representable_until(y, system)  # a finite state may have an inf energy
        if reached < problem.t.size:
            raise StateOverflow(reached)
        return Trajectory(y, self.evaluations_per_step * n_steps * y0.shape[1])


@dataclass(frozen=True)
class AdaptiveMethod(Method):
    """scipy.integrate's solver class ``scipy_name`` (also its ``solve_ivp`` name)."""

    scipy_name: str = ""
    stepping: ClassVar[str] = "adaptive"

    def integrate(
        self,
        problem: InitialValueProblem,
        *,
        rtol: float,
        atol: float,
        max_evaluations: int,
        engine: str,
    ) -> Trajectory:
        states, evaluations, failures = integrate_adaptive(
            self.scipy_name,
            problem.system,
            problem.force,
            problem.y0,
            problem.t,
            rtol,
            atol,
            label=self.name,
            max_evaluations=max_evaluations,
        )
        return Trajectory(states, evaluations, tuple(failures))


@dataclass(frozen=True)
class ExactMethod(Method):
    """The reference: the matrix exponential of the augmented linear system."""

    stepping: ClassVar[str] = "exact"

    def integrate(
        self,
        problem: InitialValueProblem,
        *,
        rtol: float,
        atol: float,
        max_evaluations: int,
        engine: str,
    ) -> Trajectory:
        return Trajectory(problem.reference, 0)

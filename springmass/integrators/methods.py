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
from .adaptive import adaptive_reference, integrate_adaptive
from .affine_map import affine_step_map, input_sequence, scan_inputs
from .divergence import representable_until, step_until_overflow
from .exact import exact_trajectory
from .exact_loads import exact_load_trajectory, reference_kind
from .fixed_step import StepFunction, augment, integrate_loop, one_step_map, propagate
from .general_load import Load, grid_impulses, is_general_load
from .trajectory import StateOverflow, Trajectory


@dataclass(frozen=True, eq=False)
class InitialValueProblem:
    """What a method integrates: a system, its force, initial states and the output times.

    Attributes
    ----------
    system : LinearSystem
    force : HarmonicForce, load or None
        ``None`` for free vibration; a load follows the protocol of :mod:`.general_load`.
    y0 : ndarray, shape (2n, m)
        ``m`` initial states as columns ``[x0; v0]`` [m, m/s].
    t : ndarray, shape (k,)
        Output times ``t_k = k * step`` [s].
    step : float
        The output step [s] (a fixed-step method's step).
    nonlinear : NonlinearForces or None
        Forces added to the left side (:mod:`springmass.nonlinear`); ``None`` for a linear
        system. Every method then runs :func:`springmass.nonlinear.time_response.integrate`.
    """

    system: LinearSystem
    force: HarmonicForce | Load | None
    y0: np.ndarray
    t: np.ndarray
    step: float
    nonlinear: object = None

    @cached_property
    def reference(self) -> np.ndarray:
        """The reference states at ``t``, shape (2n, k, m): computed once, however often asked.

        Exact (the matrix exponential) for no force, a HarmonicForce and every load with an
        exact solution; a tight adaptive solve for the others (a chirp): see
        :attr:`reference_kind`.
        """
        force = self.force
        if self.nonlinear is not None:
            from ..nonlinear.time_response import reference

            return reference(self)
        if not is_general_load(force):
            Y0 = augment(self.y0, force)
            n_steps = self.t.size - 1
            return exact_trajectory(self.system, force, Y0, self.step, n_steps)[: self.y0.shape[0]]
        if self.reference_kind == "exact":  # the matrix exponential piece by piece
            return exact_load_trajectory(self.system, force, self.y0, self.t)
        return adaptive_reference(self.system, force, self.y0, self.t)

    @property
    def reference_kind(self) -> str:
        """``"exact"`` or ``"adaptive"``: what :attr:`reference` is (the error of a method
        is measured against it)."""
        if self.nonlinear is not None:
            from ..nonlinear import time_response

            return time_response.reference_kind(self)
        return reference_kind(self.force)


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
    """A step function ``step(problem, t, y, h) -> y_next`` and its force evaluations per step.

    Under a general load both engines take the load's values where the step asks for them,
    and meet an ideal impulse on the step grid (:class:`~.general_load.GridImpulses`): at
    the first grid time at or after it, with a line in :attr:`Trajectory.warnings` when that
    is late; the ``"map"`` engine solves the method's affine recurrence (:mod:`.affine_map`).
    """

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
        if problem.nonlinear is not None:
            return _nonlinear(self, problem, rtol, atol, max_evaluations)
        system, force, y0, h = problem.system, problem.force, problem.y0, problem.step
        n_steps = problem.t.size - 1
        if is_general_load(force):
            return self._integrate_load(problem, engine)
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

    def _integrate_load(self, problem: InitialValueProblem, engine: str) -> Trajectory:
        system, load, h = problem.system, problem.force, problem.step
        n_steps = problem.t.size - 1
        impulses = grid_impulses(system, load, h, n_steps)
        y0 = problem.y0
        if impulses.index.size and impulses.index[0] == 0:  # the state at t_0 is after it
            y0 = y0 + impulses.jump[:, :1]
        if engine == "map":
            T, offsets, G = affine_step_map(self.step, system, h)
            U = input_sequence(G, offsets, load, h, n_steps)
            later = impulses.index > 0
            U[:, impulses.index[later] - 1] += impulses.jump[:, later]
            with np.errstate(over="ignore", invalid="ignore"):
                y = propagate(T, y0, n_steps) + scan_inputs(T, U)[:, :, None]
            reached = representable_until(y, system)
            if reached < problem.t.size:
                start = max(reached - 1, 0)
                step_until_overflow(self.step, system, load, y, start, h, impulses)
                reached = representable_until(y, system)
        else:
            y = integrate_loop(self.step, system, load, y0, h, n_steps, impulses=impulses)[0]
            reached = representable_until(y, system)
        if reached < problem.t.size:
            raise StateOverflow(reached)
        evaluations = self.evaluations_per_step * n_steps * y0.shape[1]
        return Trajectory(y, evaluations, warnings=impulses.warnings)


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
        if problem.nonlinear is not None:
            return _nonlinear(self, problem, rtol, atol, max_evaluations)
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
        if problem.nonlinear is not None:
            return _nonlinear(self, problem, rtol, atol, max_evaluations)
        return Trajectory(problem.reference, 0)


def _nonlinear(method: Method, problem, rtol, atol, max_evaluations) -> Trajectory:
    from ..nonlinear import time_response

    return time_response.integrate(
        method, problem, rtol=rtol, atol=atol, max_evaluations=max_evaluations
    )

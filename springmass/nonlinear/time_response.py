"""Every registry method on a nonlinear system, and the reference it is measured against.

- fixed-step methods: the step loop on the general right-hand side (the linear map does not
  exist), implicit ones in their Newton form (:mod:`.steps`; stick or slip per step with
  friction, :mod:`.friction_step`), a one-DOF explicit Runge-Kutta run on floats
  (:mod:`.scalar`) and a one-DOF friction oscillator's implicit steps on floats
  (:mod:`.scalar_friction`);
- adaptive methods: scipy's solver with event location (:mod:`.adaptive`);
- ``exact``: the reference itself, the closed form where one exists (:mod:`.exact`: the
  free undamped Duffing oscillator, free Coulomb friction), else DOP853 at rtol 1e-12.

A trajectory that leaves a softening spring's well (:func:`.events.escape_bounds`) raises
:class:`Escaped`, which the simulation reports like a divergence.
"""

from __future__ import annotations

from functools import partial

import numpy as np

from ..integrators.adaptive import REFERENCE_ATOL, REFERENCE_MAX_EVALUATIONS, REFERENCE_RTOL
from ..integrators.divergence import representable_until
from ..integrators.fixed_step import forcing_of
from ..integrators.general_load import StepLoad, grid_impulses
from ..integrators.tableaux import rk_step
from ..integrators.trajectory import StateOverflow, Trajectory
from ..system import HarmonicForce
from . import scalar, scalar_friction
from .adaptive import integrate_events
from .events import escape_bounds
from .exact import coulomb_free, duffing_amplitude, duffing_free
from .forces import CoulombFriction, CubicSpring
from .problem import NonlinearProblem
from .steps import IMPLICIT_STEPS


class Escaped(ArithmeticError):
    """A trajectory left a softening spring's well at ``time`` [s] (``reached`` output
    times were inside it)."""

    def __init__(self, time: float, reached: int, bound: float):
        self.what = (
            f"the motion escaped the softening spring's well (|x| > {bound:.4g} m, ten times "
            "sqrt(k/|k3|))"
        )
        super().__init__(f"{self.what} at t = {time:g} s")
        self.time, self.reached, self.bound = time, reached, bound


def exact_kind(problem) -> str | None:
    """``"duffing"`` or ``"coulomb"`` when the problem has a closed form, else ``None``."""
    system, nl = problem.system, problem.nonlinear
    if system.n_dof != 1 or problem.force is not None or np.any(system.C):
        return None
    k, elements = float(system.K[0, 0]), nl.elements
    if elements and all(isinstance(e, CubicSpring) for e in elements):
        k3 = sum(e.coefficient for e in elements)
        m = float(system.M[0, 0])
        if k3 > 0 or (k3 < 0 and k > 0):
            try:
                for x0, v0 in problem.y0.T:
                    duffing_amplitude(m, k, k3, x0, v0)
            except ValueError:  # escapes: the adaptive reference reports where
                return None
            return "duffing"
    if elements and all(isinstance(e, CoulombFriction) for e in elements) and k > 0:
        return "coulomb"
    return None


def reference_kind(problem) -> str:
    """``"exact"`` or ``"adaptive"``."""
    return "exact" if exact_kind(problem) else "adaptive"


def reference(problem) -> np.ndarray:
    """The reference states at ``problem.t``, shape (2n, k, m).

    Raises :class:`Escaped`, or ``ArithmeticError`` when the adaptive reference gives up.
    """
    kind, system, t = exact_kind(problem), problem.system, problem.t
    if kind is not None:
        m, k = float(system.M[0, 0]), float(system.K[0, 0])
        out = np.empty((2, t.size, problem.y0.shape[1]))
        for i, (x0, v0) in enumerate(problem.y0.T):
            if kind == "duffing":
                k3 = sum(e.coefficient for e in problem.nonlinear.elements)
                out[0, :, i], out[1, :, i] = duffing_free(m, k, k3, x0, v0, t)
            else:
                F = sum(e.force_level for e in problem.nonlinear.elements)
                out[0, :, i], out[1, :, i] = coulomb_free(m, k, F, x0, v0, t)
        return out
    states, _, failures, escaped = integrate_events(
        "DOP853",
        system,
        problem.force,
        problem.nonlinear,
        problem.y0,
        t,
        REFERENCE_RTOL,
        REFERENCE_ATOL,
        "the adaptive reference",
        REFERENCE_MAX_EVALUATIONS,
    )
    if escaped is not None:
        _raise_escape(problem, escaped)
    if failures:
        raise ArithmeticError(failures[0])
    return states


def _raise_escape(problem, time: float):
    bounds = escape_bounds(problem.system, problem.nonlinear)
    reached = int(np.searchsorted(problem.t, time, side="right"))
    raise Escaped(time, reached, min(bound for _, bound in bounds))


def check_escape(problem, states: np.ndarray) -> None:
    """Raise :class:`Escaped` at the first output time a state (2n, k, m) is outside a
    softening spring's bound."""
    n = problem.system.n_dof
    first = None
    for b, bound in escape_bounds(problem.system, problem.nonlinear):
        with np.errstate(invalid="ignore"):
            out = np.abs(np.einsum("i,ikm->km", b, states[:n])) > bound
        rows = np.flatnonzero(out.any(axis=1))
        if rows.size and (first is None or rows[0] < first[0]):
            first = (int(rows[0]), bound)
    if first is not None:
        raise Escaped(float(problem.t[first[0]]), first[0], first[1])


def integrate(method, problem, *, rtol: float, atol: float, max_evaluations: int) -> Trajectory:
    """``method`` (a registry entry) on a problem with ``problem.nonlinear`` forces."""
    if method.stepping == "exact":
        return Trajectory(problem.reference, 0)
    if method.stepping == "adaptive":
        states, evaluations, failures, escaped = integrate_events(
            method.scipy_name,
            problem.system,
            problem.force,
            problem.nonlinear,
            problem.y0,
            problem.t,
            rtol,
            atol,
            method.name,
            max_evaluations,
        )
        if escaped is not None:
            _raise_escape(problem, escaped)
        return Trajectory(states, evaluations, tuple(failures))
    return _fixed_step(method, problem)


def _fixed_step(method, problem) -> Trajectory:
    system, force, y0, h = problem.system, problem.force, problem.y0, problem.step
    n_steps = problem.t.size - 1
    warnings = ()
    step = method.step
    tableau = step.args[0] if isinstance(step, partial) and step.func is rk_step else None
    y, failures = None, 0
    if scalar.applies(system, force, problem.nonlinear):
        if tableau is not None:
            y = scalar.rk_run(tableau, system, force, problem.nonlinear, y0, h, n_steps)
        elif scalar_friction.applies(system, force, problem.nonlinear, method.name):
            y = scalar_friction.run(method.name, system, force, problem.nonlinear, y0, h, n_steps)
        else:
            y = scalar.semi_implicit_run(
                method.name, system, force, problem.nonlinear, y0, h, n_steps
            )
    if y is None:
        impulses = None
        forcing = forcing_of(force)
        if force is not None and not isinstance(force, HarmonicForce):
            impulses = grid_impulses(system, force, h, n_steps)
            warnings = impulses.warnings
        p = NonlinearProblem(system, forcing, problem.nonlinear)
        y = _loop(IMPLICIT_STEPS.get(method.name, step), p, forcing, y0, h, n_steps, impulses)
        failures = p.newton_failures
    check_escape(problem, y)
    reached = representable_until(y, system)
    if reached < problem.t.size:
        raise StateOverflow(reached)
    if failures:
        warnings = (
            *warnings,
            f"{method.name}'s Newton iterations stopped short of their tolerance in "
            f"{failures:,} of {n_steps * y0.shape[1]:,} steps",
        )
    return Trajectory(y, method.evaluations_per_step * n_steps * y0.shape[1], warnings=warnings)


def _loop(step, p, forcing, y0, h, n_steps, impulses) -> np.ndarray:
    """``n_steps`` steps of ``step`` from ``y0`` (2n, m): states (2n, n_steps + 1, m),
    ``nan`` after the first non-finite one; impulses added on the grid, as the linear
    loop (:func:`~springmass.integrators.fixed_step.integrate_loop`) does."""
    jumps = {} if impulses is None else impulses.by_index()
    y = np.full((y0.shape[0], n_steps + 1, y0.shape[1]), np.nan)
    state = y0 + jumps[0] if 0 in jumps else y0
    y[:, 0] = state
    with np.errstate(over="ignore", invalid="ignore"):
        for k in range(n_steps):
            if isinstance(forcing, StepLoad):
                forcing.start = k * h
            state = step(p, k * h, state, h)
            if k + 1 in jumps:
                state = state + jumps[k + 1]
            if not np.all(np.isfinite(state)):
                break
            y[:, k + 1] = state
    return y

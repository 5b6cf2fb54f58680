"""Time simulation: the output grid, the engines, and the error against the exact solution."""

from __future__ import annotations

import dataclasses

import numpy as np
from numpy.typing import ArrayLike

from .integrators import get_method
from .integrators.divergence import representable_until
from .integrators.general_load import Load, is_load
from .integrators.methods import InitialValueProblem, StateOverflow
from .integrators.step_advice import (
    STIFFENED,
    coarse_step_warning,
    error_hint,
    fastest_motion,
    meaningless_warning,
    stability_hint,
    stiffened,
)
from .loads import load_frequency
from .modal import modal_analysis
from .nonlinear.time_response import Escaped
from .results import ModalResult, TimeSeries
from .system import HarmonicForce, LinearSystem, real_array, require_system

#: Most output times a run may hold (each a row of ``timeseries.csv`` per initial state).
MAX_POINTS = 1_000_000
#: Most degrees of freedom a time simulation may have: every engine forms dense functions
#: of the ``2n x 2n`` state matrix (about 20 exponentials or step maps): O(n^3) time and
#: O(n^2) memory, 3 s at 200 DOF and 10,000 steps.
MAX_SIMULATION_DOF = 200
#: Defaults for the adaptive solvers.
DEFAULT_RTOL = 1e-9
DEFAULT_ATOL = 1e-12
#: Right-hand-side evaluations an adaptive solver may spend per initial state: about 2 s of
#: scipy's RK45 here, some 500 periods at rtol 1e-9. ``simulation.max_evaluations`` raises it.
DEFAULT_MAX_EVALUATIONS = 300_000
#: The engines of the fixed-step methods (see :func:`integrate`).
ENGINES = ("map", "loop")
#: What to do when a motion escapes a softening spring's well.
ESCAPE_HINT = (
    "its energy exceeds the top of the well, k^2/(4|k3|): lower the initial state or the "
    "forcing, or stiffen the spring"
)
#: Largest ``(fastest rate) x duration`` [rad] a run may span: beyond it, ``omega t`` has
#: no significant digit left in double precision.
MAX_PHASE = 1e9


class SimulationDiverged(ArithmeticError):
    """The numerical state stopped being finite.

    Attributes
    ----------
    time_reached : float
        The last time [s] at which the state was finite.
    hint : str
        What to change (a smaller step, a stable method).
    """

    def __init__(self, message: str, time_reached: float, hint: str):
        super().__init__(f"{message} at t = {time_reached:g} s; {hint}")
        self.time_reached = time_reached
        self.hint = hint


def output_count(duration: float, step: float) -> int:
    """How many output times a run of ``duration`` [s] at ``step`` [s] has: the start and
    ``floor(duration / step)`` steps, a duration within ``1e-9`` steps of whole counting as
    whole (see :func:`output_grid`)."""
    return int(np.floor(duration / step + 1e-9)) + 1


def output_grid(duration: float, step: float) -> tuple[np.ndarray, str | None]:
    """Times ``t_k = k * step`` for ``k = 0..N``, ``N = floor(duration / step)``.

    A duration within ``1e-9`` steps of a whole number of steps counts as whole. Otherwise
    the run ends at the last whole step before ``duration`` and a warning says so: the grid
    stays uniform and every method sees the same times.
    """
    step, duration = _number("step", step), _number("duration", duration)
    ratio = duration / step
    n = output_count(duration, step) - 1
    if n < 1:
        raise ValueError(f"`step` ({step:g} s) must not exceed `duration` ({duration:g} s)")
    if n + 1 > MAX_POINTS:
        raise ValueError(
            f"`step` gives {n + 1} output times, more than the limit of {MAX_POINTS}; "
            f"use a step larger than {duration / MAX_POINTS:.4g} s or a shorter duration"
        )
    t = np.arange(n + 1) * step
    warning = None
    if abs(ratio - n) > 1e-9:
        warning = (
            f"duration {duration:g} s is not a whole number of steps of {step:g} s: "
            f"the run ends at t = {t[-1]:g} s"
        )
    return t, warning


def _number(name: str, value, positive: bool = True) -> float:
    """``value`` as a finite float, > 0 (``positive``) or >= 0; ``ValueError`` naming
    ``name`` otherwise (``True`` is not a number here)."""
    rule = "> 0" if positive else ">= 0"
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"`{name}` must be a finite number {rule}; got {value}")
    a = real_array(name, value)
    if a.ndim != 0:
        raise ValueError(f"`{name}` must be one number {rule}; got shape {a.shape}")
    number = float(a)
    if not np.isfinite(number) or number < 0 or (positive and number == 0):
        raise ValueError(f"`{name}` must be a finite number {rule}; got {number:g}")
    return number


def _check_engine(engine) -> None:
    if not (isinstance(engine, str) and engine in ENGINES):
        raise ValueError(f"`engine` must be one of {', '.join(map(repr, ENGINES))}; got {engine!r}")


def check_settings(
    integrator: str, rtol: float, atol: float, engine: str, max_evaluations: int
) -> tuple[float, float, int]:
    """The solver settings of :func:`integrate`, checked: ``(rtol, atol, max_evaluations)``.

    ``ValueError`` naming the parameter when ``integrator`` is not a registry name,
    ``rtol`` is not a finite number > 0, ``atol`` not one >= 0, ``engine`` not one of
    :data:`ENGINES` or ``max_evaluations`` not a whole number >= 1.
    """
    if not isinstance(integrator, str):
        raise ValueError(f"`integrator` must be a method's name (text); got {integrator!r}")
    get_method(integrator)
    rtol, atol = _number("rtol", rtol), _number("atol", atol, positive=False)
    _check_engine(engine)
    if isinstance(max_evaluations, (bool, np.bool_)) or not isinstance(
        max_evaluations, (int, np.integer)
    ):
        raise ValueError(f"`max_evaluations` must be a whole number >= 1; got {max_evaluations!r}")
    if max_evaluations < 1:
        raise ValueError(f"`max_evaluations` must be >= 1; got {max_evaluations}")
    return rtol, atol, int(max_evaluations)


def initial_states(x0: ArrayLike, v0: ArrayLike, n: int) -> tuple[np.ndarray, np.ndarray]:
    """``x0`` and ``v0`` as finite arrays of shape (m, n), ``m >= 1`` (a shape (n,) is one
    state); ``ValueError`` naming the parameter otherwise."""
    out = []
    for name, value in (("x0", x0), ("v0", v0)):
        a = np.atleast_2d(real_array(name, value))
        if a.ndim != 2 or a.shape[1] != n or a.shape[0] == 0:
            raise ValueError(
                f"`{name}` must have shape (m, {n}) (m initial states of {n} DOF) or ({n},); "
                f"got shape {np.shape(value)}"
            )
        if not np.all(np.isfinite(a)):
            raise ValueError(f"`{name}` must contain only finite numbers")
        out.append(a)
    if out[0].shape != out[1].shape:
        raise ValueError(
            f"`x0` and `v0` must have the same shape; got {out[0].shape} and {out[1].shape}"
        )
    return out[0], out[1]


def integrate(
    system: LinearSystem,
    force: HarmonicForce | Load | None,
    x0: np.ndarray,
    v0: np.ndarray,
    duration: float,
    step: float,
    integrator: str = "rk4",
    rtol: float = DEFAULT_RTOL,
    atol: float = DEFAULT_ATOL,
    engine: str = "map",
    max_evaluations: int = DEFAULT_MAX_EVALUATIONS,
    modes: ModalResult | None = None,
    nonlinear=None,
) -> TimeSeries:
    """Simulate ``system`` from each initial state and compare with the exact solution.

    Parameters
    ----------
    system : LinearSystem
    force : HarmonicForce, load or None
        ``None`` for free vibration; a load of ``springmass.loads`` (issue 11) is met by
        every method (see :mod:`springmass.integrators.general_load`).
    x0, v0 : array_like, shape (m, n)
        Initial displacements [m] and velocities [m/s] of ``m`` initial states.
    duration, step : float
        Length of the run and output step [s]; see :func:`output_grid`.
    integrator : str
        A key of :data:`springmass.integrators.INTEGRATORS`.
    rtol, atol : float
        Tolerances of the adaptive solvers (unused by fixed-step methods).
    max_evaluations : int
        Work limit of an adaptive solver per initial state; past it the solver stops as
        if it had failed (a warning, ``nan`` after the time reached).
    engine : {"map", "loop"}
        Fixed-step methods only: ``"map"`` forms the method's one-step linear map and
        propagates it without a Python loop over steps; ``"loop"`` calls the step function
        once per step. Both give the same numbers to rounding.
    modes : ModalResult, optional
        The system's :func:`~springmass.modal.modal_analysis`, when the caller has it.
    nonlinear : springmass.nonlinear.NonlinearForces, optional
        Forces added to the left side, ``M a + C v + K x + f_nl(x, v) = f(t)``; the
        reference is then a closed form where one exists, else a tight adaptive solve.

    Raises
    ------
    ValueError
        Naming the parameter: ``system`` not a :class:`LinearSystem`, ``force`` not a
        :class:`HarmonicForce` of ``n`` entries, ``x0``/``v0`` not finite of shape (m, n),
        a ``duration``/``step`` that is not a finite number > 0 (see :func:`output_grid`),
        and the settings of :func:`check_settings`.
    SimulationDiverged
        When the state of a fixed-step method (or its energy) overflows.

    Notes
    -----
    An adaptive solver that gives up does not raise: the states after the last time it
    reached are ``nan`` and :attr:`TimeSeries.warnings` says so.
    """
    require_system(system)
    rtol, atol, max_evaluations = check_settings(integrator, rtol, atol, engine, max_evaluations)
    problem, grid_warning = initial_value_problem(system, force, x0, v0, duration, step, nonlinear)
    return solve(
        problem,
        integrator,
        rtol=rtol,
        atol=atol,
        max_evaluations=max_evaluations,
        engine=engine,
        modes=modes,
        warnings=(grid_warning,) if grid_warning else (),
    )


def initial_value_problem(
    system: LinearSystem,
    force: HarmonicForce | Load | None,
    x0: ArrayLike,
    v0: ArrayLike,
    duration: float,
    step: float,
    nonlinear=None,
) -> tuple[InitialValueProblem, str | None]:
    """The checked problem of :func:`integrate` and the output grid's warning (or None).

    ``ValueError`` naming the parameter as :func:`integrate` describes; more than
    :data:`MAX_SIMULATION_DOF` DOF is refused.
    """
    require_system(system)
    n = system.n_dof
    if n > MAX_SIMULATION_DOF:
        raise ValueError(
            f"`system` has {n} DOF; a time simulation handles at most {MAX_SIMULATION_DOF}"
        )
    x0, v0 = initial_states(x0, v0, n)
    _check_force(force, n)
    t, grid_warning = output_grid(duration, step)
    y0 = np.concatenate((x0, v0), axis=1).T  # (2n, m)
    if nonlinear is not None and getattr(nonlinear, "n_dof", None) != n:
        raise ValueError(f"`nonlinear` must be a NonlinearForces on {n} DOF; got {nonlinear!r}")
    problem = InitialValueProblem(system, force, y0, t, float(step), nonlinear)
    return problem, grid_warning


def solve(
    problem: InitialValueProblem,
    integrator: str,
    *,
    rtol: float = DEFAULT_RTOL,
    atol: float = DEFAULT_ATOL,
    max_evaluations: int = DEFAULT_MAX_EVALUATIONS,
    engine: str = "map",
    modes: ModalResult | None = None,
    warnings: tuple[str, ...] = (),
) -> TimeSeries:
    """Integrate a checked ``problem`` with ``integrator`` beside its exact reference.

    The settings are those of :func:`integrate`, already checked (:func:`check_settings`).
    ``modes`` is the system's :func:`~springmass.modal.modal_analysis` when the caller has
    it; ``warnings`` (the grid's) come first in :attr:`TimeSeries.warnings`. The reference
    is the problem's own, computed once however many methods or tolerances are solved.
    """
    method = get_method(integrator)
    system, force, t, step = problem.system, problem.force, problem.t, problem.step
    n = system.n_dof
    modes = modal_analysis(system) if modes is None else modes
    try:
        exact = problem.reference
    except Escaped as exc:
        raise SimulationDiverged(
            f"the reference solution diverged: {exc.what}", exc.time, ESCAPE_HINT
        ) from None
    _check_finite(exact, t, system)
    # the advice on the step is of the system as stiff as its reference motion makes it
    tangent = stiffened(system, problem.nonlinear, exact[:n].T, exact[n:].T)
    try:
        trajectory = method.integrate(
            problem, rtol=rtol, atol=atol, max_evaluations=max_evaluations, engine=engine
        )
    except Escaped as exc:
        raise SimulationDiverged(
            f"{integrator} diverged: {exc.what}", exc.time, ESCAPE_HINT
        ) from None
    except StateOverflow as exc:
        raise SimulationDiverged(
            f"{integrator} diverged: the state overflowed",
            float(t[exc.reached - 1]),
            stability_hint(integrator, tangent, step),
        ) from None

    warnings = [*warnings, *trajectory.failures, *trajectory.warnings]
    omega_max, natural = float(modes.natural_frequencies[-1]), "highest natural frequency"
    if tangent is not system and method.stepping == "fixed":  # an output step resolves
        # the motion's frequencies, not the tangent's: the stiffened system is the stepper's
        omega_max, natural = float(modal_analysis(tangent).natural_frequencies[-1]), STIFFENED
    omega_force = load_frequency(force)
    coarse = coarse_step_warning(omega_max, step, integrator, omega_force, natural)
    if coarse:
        warnings.append(coarse)

    def split(states):  # (2n, k, m) -> x, v of shape (m, k, n)
        return states[:n].transpose(2, 1, 0), states[n:].transpose(2, 1, 0)

    x, v = split(trajectory.states)
    x_exact, v_exact = split(exact)
    ts = TimeSeries(
        system=system,
        force=force,
        modes=modes,
        integrator=integrator,
        step=float(step),
        t=t,
        x=x,
        v=v,
        x_exact=x_exact,
        v_exact=v_exact,
        evaluations=int(trajectory.evaluations),
        warnings=tuple(warnings),
        reference_kind=problem.reference_kind,
        nonlinear=problem.nonlinear,
    )
    scale = float(np.max(np.abs(exact[:n]), initial=0.0))
    if scale > 0 and ts.max_error > scale:
        hint = (
            error_hint(integrator, tangent, step, fastest_motion(omega_max, omega_force, natural))
            if method.stepping == "fixed"
            else "tighten rtol/atol or use another method"
        )
        ts = dataclasses.replace(
            ts, warnings=(*warnings, meaningless_warning(integrator, ts.max_error, scale, hint))
        )
    return ts


def _check_force(force, n: int) -> None:
    if is_load(force) and not isinstance(force, HarmonicForce):
        if force.n_dof != n:
            raise ValueError(f"`force` must act on {n} DOF; got a load of {force.n_dof}")
        return
    if force is not None and not isinstance(force, HarmonicForce):
        # (a load of springmass.loads is the other accepted kind, taken above)
        raise ValueError(f"`force` must be a HarmonicForce or None; got {type(force).__name__}")
    if force is not None and force.amplitude.size != n:
        raise ValueError(f"force `amplitude` must have {n} entries; got {force.amplitude.size}")


def _check_finite(exact: np.ndarray, t: np.ndarray, system: LinearSystem) -> None:
    """The exact solution (and its energy) must be representable: else no result is."""
    reached = representable_until(exact, system)
    if reached < t.size:
        raise SimulationDiverged(
            "the exact solution overflows double precision",
            float(t[max(reached - 1, 0)]),
            "the scenario's magnitudes (forces, stiffnesses, initial states) are out of range; "
            "rescale the units",
        )


__all__ = [
    "MAX_POINTS",
    "MAX_SIMULATION_DOF",
    "SimulationDiverged",
    "initial_value_problem",
    "integrate",
    "output_count",
    "output_grid",
    "solve",
]

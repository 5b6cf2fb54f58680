"""Integrators side by side: convergence order, work-precision and energy drift.

For one system and its initial states, every chosen method runs against the exact solution
(the matrix exponential):

- fixed-step methods at a set of halving steps, giving the max error per step and the
  order fitted to it (:func:`fit_order`);
- adaptive methods at a set of relative tolerances (they have no step to halve), giving
  points of the work-precision diagram only;
- every method once more at the scenario's own step (and ``rtol``), whose trajectory feeds
  the overlay, error-history and energy plots.

Errors are ``max |x - x_exact|`` [m] over every output time, DOF and initial state, on the
uniform grid ``t_k = k * step`` of :func:`springmass.simulation.output_grid` (adaptive
methods are sampled on the scenario's grid).

Wall time
    Best (smallest) of ``repeats`` runs of the method's own engine, measured with
    :func:`time.perf_counter` (fewer once the runs took :data:`TIMING_BUDGET` in all, when
    the noise that repeating removes is small against the run itself): the
    one-step linear map and its doubling propagation for a fixed-step method (what
    :func:`springmass.simulation.integrate` runs with ``engine="map"``),
    ``scipy.integrate.solve_ivp`` for an adaptive one. The exact
    reference, the error computation and result packaging are *not* timed. With the map
    engine a fixed-step run costs about ``log2(N)`` matrix products whatever the method, so
    it is not a like-for-like cost against ``solve_ivp``'s step loop: each fixed-step point
    is also timed stepping one step at a time (``engine="loop"`` over at most
    :data:`LOOP_TIMING_STEPS` steps, scaled to the run: ``MethodResult.loop_times``), and the
    right-hand-side evaluations show a method's textbook cost exactly.
    Times vary from run to run (sub-millisecond ones with machine load and BLAS threads;
    the evaluation counts are exact); nothing here is meant to be byte-reproducible.

Pure numerical core: numpy and scipy only; it never prints, exits or touches files.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from .integrators import INTEGRATORS, get_method
from .order_fit import FAR_ORDER, ROUNDING_FLOOR, far_order_warning, fit_order, fitted_order
from .results import Comparison, MethodResult, ModalResult, TimeSeries
from .simulation import (
    DEFAULT_ATOL,
    DEFAULT_MAX_EVALUATIONS,
    DEFAULT_RTOL,
    MAX_POINTS,
    SimulationDiverged,
    check_settings,
    initial_value_problem,
    output_count,
    output_grid,
    solve,
)
from .system import HarmonicForce, LinearSystem, real_array, require_system

__all__ = [
    "DEFAULT_INTEGRATORS",
    "DEFAULT_RTOLS",
    "DEFAULT_STEP_FACTORS",
    "FAR_ORDER",
    "LOOP_TIMING_STEPS",
    "ROUNDING_FLOOR",
    "TIMING_BUDGET",
    "compare",
    "default_steps",
    "error_history",
    "far_order_warning",
    "fit_order",
    "fitted_order",
    "relative_energy_error",
]

#: Methods compared when none are named.
DEFAULT_INTEGRATORS = ("euler", "euler-cromer", "rk4", "verlet", "newmark", "rk45", "dop853")
#: Fixed steps, as multiples of the scenario's step: 8x coarser to 4x finer, five halvings.
#: Coarse enough that rk4 stays above rounding (about 2e-11 m at step / 4 on the paper's
#: underdamped case), fine enough that Euler is in its asymptotic range.
DEFAULT_STEP_FACTORS = (8.0, 4.0, 2.0, 1.0, 0.5, 0.25)
#: Relative tolerances of the adaptive methods' sweep.
DEFAULT_RTOLS = tuple(float(f"1e-{k}") for k in range(3, 11))
#: Timed repeats stop once they took this long in all [s] (a long run is timed once).
TIMING_BUDGET = 0.2
#: The step-by-step loop of a fixed-step method is timed over at most this many steps and
#: scaled to the whole run (its cost is the same every step): bounded, whatever the run.
LOOP_TIMING_STEPS = 200


def error_history(ts: TimeSeries) -> np.ndarray:
    """``max |x - x_exact|`` [m] over initial states and DOFs at each time, shape (k,)."""
    return np.max(np.abs(ts.error), axis=(0, 2))


def relative_energy_error(ts: TimeSeries) -> np.ndarray:
    """``(E - E_exact) / max_t E_exact`` per initial state, shape (m, k) [-].

    For undamped free vibration ``E_exact`` is the constant ``E0``, so this is the relative
    energy drift ``(E - E0) / E0``; with damping or forcing the energy is compared with the
    exact solution's at the same time, scaled by its largest value.
    """
    exact = ts.energy_exact
    scale = np.max(np.abs(exact), axis=1, keepdims=True)
    return (ts.energy - exact) / np.where(scale > 0, scale, 1.0)


def default_steps(step: float) -> np.ndarray:
    """The fixed steps [s] of a comparison: ``step`` times :data:`DEFAULT_STEP_FACTORS`."""
    return float(step) * np.asarray(DEFAULT_STEP_FACTORS)


def check_integrators(integrators: str | Sequence[str]) -> tuple[str, ...]:
    """``integrators`` as registry names, repeats dropped; ValueError naming the bad one."""
    if isinstance(integrators, str):  # one name, not its letters
        integrators = (integrators,)
    try:
        names = tuple(dict.fromkeys(integrators))  # keep order, drop repeats
    except TypeError:
        raise ValueError(
            f"`integrators` must be a list of integrator names; got {integrators!r:.60}"
        ) from None
    for name in names:
        if not isinstance(name, str):
            raise ValueError(f"`integrators` must be integrator names (text); got {name!r}")
    if not names:
        raise ValueError("`integrators` must name at least one integrator")
    for name in names:
        get_method(name)  # ValueError naming it and listing the known ones
        if name == "exact":
            raise ValueError(
                "`integrators`: 'exact' is the reference every method is compared "
                f"with; leave it out (choose from: "
                f"{', '.join(n for n in INTEGRATORS if n != 'exact')})"
            )
    return names


def check_steps(steps: ArrayLike, duration: float) -> np.ndarray:
    """``steps`` [s], coarsest first; ValueError unless each is > 0 and fits ``duration``."""
    h = real_array("steps", steps).ravel()
    if h.size == 0 or not np.all(np.isfinite(h) & (h > 0)):
        raise ValueError(f"`steps` (--steps) must be finite numbers > 0; got {h.tolist()}")
    if np.any(h > duration * (1 + 1e-9)):
        raise ValueError(
            f"`steps` (--steps) must not exceed the duration ({duration:g} s); got {h.max():g} s"
        )
    finest = float(h.min())
    if output_count(duration, finest) > MAX_POINTS:
        raise ValueError(
            f"`steps` (--steps): the finest step {finest:g} s needs {duration / finest + 1:.3g} "
            f"output times over {duration:g} s, more than {MAX_POINTS:,}; pass coarser --steps "
            f"(> {duration / MAX_POINTS:.4g} s)"
        )
    return np.unique(h)[::-1]  # coarsest first, no repeats


def _best_time(action, repeats: int) -> float:
    """Best wall time [s] of up to ``repeats`` calls of ``action`` (the policy: the module
    docstring's "Wall time")."""
    best, spent = float("inf"), 0.0
    for _ in range(repeats):
        start = time.perf_counter()
        action()
        elapsed = time.perf_counter() - start
        best, spent = min(best, elapsed), spent + elapsed
        if spent > TIMING_BUDGET:
            break
    return best


def _loop_time(method, problem, seconds: float, repeats: int) -> float:
    """Wall time [s] of a fixed-step method stepping through ``problem`` one step at a time
    (what scipy's solvers do): the best of ``repeats`` loops over the first
    :data:`LOOP_TIMING_STEPS` steps, scaled to the whole run. An adaptive method is a step
    loop already, and a nonlinear run has no fast path: both are their own ``seconds``."""
    if method.stepping != "fixed" or problem.nonlinear is not None:
        return seconds
    n_steps = problem.t.size - 1
    timed = min(n_steps, LOOP_TIMING_STEPS)
    prefix = dataclasses.replace(problem, t=problem.t[: timed + 1])

    def loop():
        method.integrate(prefix, rtol=0.0, atol=0.0, max_evaluations=0, engine="loop")

    return _best_time(loop, repeats) * n_steps / max(timed, 1)


def compare(
    system: LinearSystem,
    force: HarmonicForce | None,
    x0: ArrayLike,
    v0: ArrayLike,
    duration: float,
    step: float,
    integrators: str | Sequence[str] = DEFAULT_INTEGRATORS,
    steps: ArrayLike | None = None,
    repeats: int = 3,
    *,
    rtols: ArrayLike = DEFAULT_RTOLS,
    rtol: float = DEFAULT_RTOL,
    atol: float = DEFAULT_ATOL,
    modes: ModalResult | None = None,
    nonlinear=None,
) -> Comparison:
    """Run every method of ``integrators`` against the exact solution.

    Parameters
    ----------
    system, force, x0, v0, duration, step
        As for :func:`springmass.simulation.integrate`; ``step`` [s] is the scenario's step.
    integrators : sequence of str
        Registry names (not ``"exact"``, the reference); default
        :data:`DEFAULT_INTEGRATORS`.
    steps : sequence of float, optional
        Fixed steps [s] of the convergence study; default :func:`default_steps` of ``step``.
    repeats : int
        Timed runs per point; the best is kept (see the module docstring).
    rtols : sequence of float
        The adaptive methods' tolerance sweep (with ``atol`` fixed).
    rtol, atol : float
        The scenario's tolerances, for the adaptive methods' trajectory.
    modes : ModalResult, optional
        The system's :func:`~springmass.modal.modal_analysis`, when the caller has it.
    nonlinear : springmass.nonlinear.NonlinearForces, optional
        Forces added to the left side, as for :func:`springmass.simulation.integrate`.

    Raises
    ------
    ValueError
        An unknown integrator (naming it and listing the known ones), ``exact``, steps that
        are not positive, exceed ``duration`` or would need more than ``MAX_POINTS`` steps;
        a system that stays at rest (there is no motion to compare).
    SimulationDiverged
        When a fixed-step method overflows at the scenario's own step. A failure at another
        step or tolerance (an overflow, an adaptive solver giving up) is recorded as an
        infinite error and a warning instead; so is an adaptive failure at the scenario's
        ``rtol``, whose trajectory is then kept up to where the solver stopped.
    """
    names = check_integrators(integrators)
    h = check_steps(default_steps(step) if steps is None else steps, duration)
    tolerances = np.unique(real_array("rtols", rtols))[::-1]
    if tolerances.size == 0 or not np.all(np.isfinite(tolerances) & (tolerances > 0)):
        raise ValueError(f"`rtols` must be finite numbers > 0; got {tolerances.tolist()}")
    whole = isinstance(repeats, (int, np.integer)) and not isinstance(repeats, bool)
    if not (whole and repeats >= 1):
        raise ValueError(f"`repeats` must be a whole number >= 1; got {repeats!r}")
    repeats = int(repeats)
    x0 = np.atleast_2d(np.asarray(x0, dtype=float))
    v0 = np.atleast_2d(np.asarray(v0, dtype=float))
    any_fixed = any(get_method(n).stepping == "fixed" for n in names)
    grids = (*h, step) if any_fixed else (step,)
    warnings = [w for w in (output_grid(duration, s)[1] for s in grids) if w]

    problems = {}  # step -> (problem, grid warning): one exact reference per grid
    modes = [] if modes is None else [modes]  # the system's modes, once

    def measure(name, s, tol):
        require_system(system)
        checked_rtol, checked_atol, budget = check_settings(
            name, tol, atol, "map", DEFAULT_MAX_EVALUATIONS
        )
        if s not in problems:
            problems[s] = initial_value_problem(system, force, x0, v0, duration, s, nonlinear)
        problem, grid_warning = problems[s]
        ts = solve(
            problem,
            name,
            rtol=checked_rtol,
            atol=checked_atol,
            modes=modes[0] if modes else None,
            warnings=(grid_warning,) if grid_warning else (),
        )
        modes[:] = [ts.modes]
        method = get_method(name)

        def work():  # the method's own work, without the reference: what is timed
            method.integrate(problem, rtol=tol, atol=atol, max_evaluations=budget, engine="map")

        seconds = _best_time(work, repeats)
        return ts, seconds, _loop_time(method, problem, seconds, repeats)

    def failed(ts) -> bool:  # an adaptive solver that gave up leaves nan states behind
        return not np.all(np.isfinite(ts.x))

    results = []
    scale = None
    for name in names:
        method = get_method(name)
        fixed = method.stepping == "fixed"
        run, run_time, run_loop = measure(name, step, rtol)
        if failed(run):
            warnings += list(run.warnings)
        if scale is None:
            scale = float(np.max(np.abs(run.x_exact)))
            if scale == 0:  # every error would be 0: nothing to compare, nothing to plot
                raise ValueError(
                    "the system stays at rest (no initial displacement or velocity, no "
                    "forcing): give it an initial state or a forcing to compare integrators"
                )
        settings = h if fixed else tolerances
        errors, times, loop_times, evaluations = [], [], [], []
        for value in settings:
            what = f"{name} at step {value:g} s" if fixed else f"{name} at rtol {value:g}"
            same = (value == step) if fixed else (value == rtol)
            try:
                ts, seconds, loop_seconds = (
                    (run, run_time, run_loop)
                    if same
                    else measure(name, value if fixed else step, rtol if fixed else value)
                )
            except SimulationDiverged as exc:
                ts, seconds, loop_seconds = None, np.nan, np.nan
                warnings.append(f"{what}: {exc}")
            if ts is None or failed(ts):
                if ts is not None:
                    warnings += [f"{what}: {w}" for w in ts.warnings]
                errors.append(np.inf), times.append(np.nan), evaluations.append(-1)
                loop_times.append(np.nan)
                continue
            errors.append(ts.max_error), times.append(seconds), evaluations.append(ts.evaluations)
            loop_times.append(loop_seconds)
        errors = np.array(errors)
        results.append(
            MethodResult(
                name=name,
                stepping=method.stepping,
                expected_order=method.order,
                order_label=method.order_label,
                steps=h if fixed else np.empty(0),
                rtols=np.empty(0) if fixed else tolerances,
                errors=errors,
                times=np.array(times),
                evaluations=np.array(evaluations, dtype=int),
                fit=fit_order(h, errors, scale) if fixed else None,
                run=run,
                run_time=run_time,
                run_loop_time=run_loop,
                loop_times=np.array(loop_times),
            )
        )
    warnings += [w for w in map(far_order_warning, results) if w]
    return Comparison(
        system=system,
        force=force,
        duration=float(duration),
        step=float(step),
        rtol=float(rtol),
        atol=float(atol),
        steps=h,
        rtols=tolerances,
        repeats=repeats,
        scale=scale,
        methods=tuple(results),
        warnings=tuple(dict.fromkeys(warnings)),
    )

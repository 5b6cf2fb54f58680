"""``sweep:`` beside ``nonlinear:`` (issue 14): what the harmonic-balance and stepped-sine
engines can do, and the work they may take, checked before any is done.

The frequency range is the sweep's own grid (``ratio``, ``frequency`` or ``frequency_hz``
from ``start`` to ``stop``): harmonic balance follows the response from ``start`` to
``stop`` through its turning points in at most ``points`` continuation points; the
stepped-sine experiment steps up the ``points`` frequencies of the grid from rest, then
down again.

Bounds (so that every accepted file finishes in bounded time):

- harmonic balance: ``points x (2 n (2H + 1))^3 <= MAX_HB_WORK``, the cost of the Hill
  eigenproblem (size ``2 n (2H + 1)``) solved at every point for its stability;
- stepped sine (``method: stepped-sine``, or ``stepped_sine: {points}`` beside harmonic
  balance, on its own ``points``): the worst case ``2 passes x points x (1 +
  STEPPED_REFINE) x STEPPED_MAX_PERIODS`` forcing periods, times an estimate of the
  integrator's steps per period ``STEPS_PER_PERIOD x max(1, omega_max / omega_start)``
  (``omega_max`` the system's highest natural frequency: the explicit integrator's step
  follows it), at most ``MAX_STEPPED_WORK`` steps (about 0.1 ms each for DOP853 on one
  DOF, measured: a few minutes; the 1-DOF float RK4 of :func:`float_steps` takes some
  3 us a step). Steps converge in tens of periods (the transient's end is extrapolated,
  :mod:`springmass.nonlinear.stepped_sine`), so typical runs are far below the bound.

One DOF runs the float RK4 at :func:`float_steps` steps per period when that is at most
``MAX_FLOAT_STEPS``: ``omega_t h <= 1/2`` at the lowest frequency, ``omega_t`` the
tangent frequency at the largest amplitude expected (the harmonic-balance curve's peak, or
the bound ``F / (c omega_start)`` of the power balance ``c omega^2 A^2 <= F omega A``),
which keeps RK4's error near ``(omega_t h)^4 / 120`` a step; otherwise DOP853.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ConfigError, Problem
from ..system import LinearSystem

#: ``sweep.harmonics`` when not given.
DEFAULT_HARMONICS = 7
#: Bound on ``points x (2 n (2H + 1))^3`` of a harmonic-balance sweep.
MAX_HB_WORK = 2e10
#: The stepped-sine experiment's settings: periods per step at most, bisections of a
#: jump's bracket, relative distance to the steady state accepted.
STEPPED_MAX_PERIODS = 150
STEPPED_REFINE = 3
STEPPED_TOLERANCE = 1e-6
#: Integrator steps per forcing period estimated at ``omega_max = omega``.
STEPS_PER_PERIOD = 40
#: Bound on the estimated integrator steps of a stepped-sine sweep (both passes).
MAX_STEPPED_WORK = 3_000_000
#: Fewest and most steps per period of the 1-DOF float RK4 (above: DOP853).
MIN_FLOAT_STEPS = 64
MAX_FLOAT_STEPS = 1024


def float_steps(system: LinearSystem, nonlinear, amplitude, omega_start: float, curve=None):
    """Steps per forcing period of the 1-DOF float RK4 (a power of two), or ``None`` for
    DOP853: more than one DOF, no amplitude bound (no curve and no damping) or a step
    above ``MAX_FLOAT_STEPS`` (see the module docstring). ``curve``: the harmonic-balance
    result the experiment runs beside, if any."""
    from ..nonlinear import CubicSpring, Stop

    if system.n_dof != 1:
        return None
    m, c, k = (float(a[0, 0]) for a in (system.M, system.C, system.K))
    F = float(np.abs(amplitude).max())
    bound = [F / (c * omega_start)] if c > 0 else []
    if curve is not None:
        bound.append(float(curve.peak.max()))
    if not bound:
        return None
    A, tangent = min(bound), k
    for e in nonlinear.elements:
        if isinstance(e, CubicSpring):
            tangent += 3 * max(e.coefficient, 0.0) * A * A
        elif isinstance(e, Stop):
            tangent += e.stiffness
    omega_t = math.sqrt(max(tangent, 0.0) / m)
    needed = 4 * math.pi * omega_t / omega_start
    steps = MIN_FLOAT_STEPS
    while steps < needed:
        steps *= 2
    return steps if steps <= MAX_FLOAT_STEPS else None


def stepped_work(points: int, omega_start: float, omega_max: float) -> int:
    """The worst-case integrator steps of a stepped-sine sweep up and down ``points``
    frequencies from ``omega_start`` [rad/s] of a system whose fastest mode is
    ``omega_max`` [rad/s] (see the module docstring)."""
    periods = 2 * points * (1 + STEPPED_REFINE) * STEPPED_MAX_PERIODS
    per_period = STEPS_PER_PERIOD * max(1.0, omega_max / omega_start)
    return math.ceil(periods * per_period)


def sweep_problems(scenario, system: LinearSystem) -> list[Problem]:
    """Why ``scenario.sweep`` cannot run on ``system`` with its ``nonlinear:`` forces;
    ``[]`` when it can."""
    sweep, problems = scenario.sweep, []
    if sweep.dofs is not None:
        problems.append(
            Problem(
                ("sweep", "dofs"),
                "is of a linear sweep; a nonlinear sweep solves and writes every DOF (remove dofs)",
            )
        )
    if scenario.base is not None:
        problems.append(
            Problem(
                ("base",),
                "with `nonlinear:` and `sweep:` is not supported: the harmonic-balance "
                "sweep takes a harmonic force (forcing:), not a ground motion",
            )
        )
    elif scenario.force_power != 0:
        problems.append(
            Problem(
                ("forcing",),
                "a rotating unbalance with `nonlinear:` and `sweep:` is not supported: "
                "the harmonic-balance sweep takes a force of fixed amplitude (a harmonic load)",
            )
        )
    if scenario.study is not None:
        problems.append(
            Problem(
                ("study",),
                "with `nonlinear:` and `sweep:` is not supported; run "
                "each case as its own scenario",
            )
        )
    if sweep.stepped_sine is not None and sweep.method == "stepped-sine":
        problems.append(
            Problem(
                ("sweep", "stepped_sine"),
                "runs the experiment beside harmonic balance; with method: stepped-sine "
                "the experiment is the sweep itself (remove stepped_sine)",
            )
        )
    kind, grid, _ = sweep.grid_range
    if grid.start <= 0:
        problems.append(
            Problem(
                ("sweep", kind, "start"),
                "must be > 0 for a nonlinear sweep (the harmonic balance of a period "
                "2 pi / omega needs omega > 0)",
            )
        )
        return problems
    try:
        omega, _ = scenario.sweep_grid(system)
    except ConfigError:  # reported by the sweep's own check
        return problems
    problem = budget_problem(scenario, system, grid.points, float(omega[0]))
    problems += [problem] if problem is not None else []
    if sweep.stepped_sine is not None and sweep.method != "stepped-sine":
        where = ("sweep", "stepped_sine", "points")
        problem = _stepped_problem(system, sweep.stepped_sine.points, float(omega[0]), where)
        problems += [problem] if problem is not None else []
    return problems


def budget_problem(
    scenario, system: LinearSystem, points: int, omega_start: float, option: str = ""
) -> Problem | None:
    """Why a nonlinear sweep of ``points`` frequencies from ``omega_start`` [rad/s] is over
    its work bound (see the module docstring), ``option`` saying where ``points`` came
    from when not from the file; ``None`` when it is not."""
    sweep = scenario.sweep
    kind = sweep.grid_range[0]
    n, H = system.n_dof, sweep.harmonics or DEFAULT_HARMONICS
    where = ("sweep", kind, "points")
    if sweep.method == "stepped-sine":
        return _stepped_problem(system, points, omega_start, where, option)
    else:
        size = 2 * n * (2 * H + 1)
        work = points * float(size) ** 3
        if work > MAX_HB_WORK:
            most = int(MAX_HB_WORK // float(size) ** 3)
            return Problem(
                where,
                f"{option}({points:,}) x a Hill matrix of size {size} (2 x {n} DOF x "
                f"{2 * H + 1} harmonic terms) cubed = {work:.3g}, over the limit of "
                f"{MAX_HB_WORK:.3g}; "
                + (
                    f"use at most {most:,} points or fewer harmonics"
                    if most >= 3
                    else "use fewer harmonics or DOF"
                ),
            )
    return None


def _stepped_problem(
    system: LinearSystem, points: int, omega_start: float, where: tuple, option: str = ""
) -> Problem | None:
    """Why a stepped-sine experiment over ``points`` frequencies is over its work bound."""
    from scipy.linalg import eigh

    w2 = eigh(system.K, system.M, eigvals_only=True)
    omega_max = float(np.sqrt(max(w2[-1], 0.0)))
    work = stepped_work(points, omega_start, omega_max)
    if work <= MAX_STEPPED_WORK:
        return None
    return Problem(
        where,
        f"{option}({points:,}) gives a stepped-sine sweep of up to {work:,} "
        f"integrator steps (2 passes x {points} frequencies x "
        f"{1 + STEPPED_REFINE} x {STEPPED_MAX_PERIODS} periods x "
        f"{work // (2 * points * (1 + STEPPED_REFINE) * STEPPED_MAX_PERIODS):,} "
        f"steps per period), over the limit of {MAX_STEPPED_WORK:,}; use fewer "
        "points, or method: harmonic-balance",
    )

"""A one-DOF system's explicit Runge-Kutta run on Python floats.

numpy spends about a microsecond on each operation, whatever the size of the array; a 1-DOF
state is two numbers, so a step of :func:`~springmass.integrators.tableaux.rk_step` on
(2, 1) arrays costs some 30 times a step on floats. For one DOF under no force or a
harmonic one, the same tableau is therefore stepped here on floats: the numbers are those of
the array step up to rounding (the same operations, in another order).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ..integrators.tableaux import ButcherTableau
from ..system import HarmonicForce, LinearSystem
from .forces import CoulombFriction, CubicSpring, NonlinearForces, QuadraticDamping, Stop


def element_function(element) -> Callable[[float, float], float]:
    """``g(d, s)`` [N] of one 1-DOF element on floats."""
    if isinstance(element, CubicSpring):
        k3 = element.coefficient
        return lambda d, s: k3 * d * d * d
    if isinstance(element, QuadraticDamping):
        c2 = element.coefficient
        return lambda d, s: c2 * s * abs(s)
    if isinstance(element, CoulombFriction):
        F = element.force_level
        return lambda d, s: F if s > 0 else (-F if s < 0 else 0.0)
    if isinstance(element, Stop):
        gap, k, side = element.gap, element.stiffness, element.side
        upper, lower = side != "negative", side != "positive"

        def stop(d, s):
            if upper and d > gap:
                return k * (d - gap)
            if lower and d < -gap:
                return k * (d + gap)
            return 0.0

        return stop
    raise TypeError(f"no float form of {type(element).__name__}")


def applies(system: LinearSystem, force, nonlinear: NonlinearForces) -> bool:
    """Whether the float path serves this run: one DOF, no force or a harmonic one."""
    return system.n_dof == 1 and (force is None or isinstance(force, HarmonicForce))


def acceleration(
    system: LinearSystem, force: HarmonicForce | None, nonlinear: NonlinearForces
) -> Callable[[float, float, float], float]:
    """``a(t, x, v)`` [m/s^2] of a 1-DOF system on floats."""
    m, c, k = float(system.M[0, 0]), float(system.C[0, 0]), float(system.K[0, 0])
    parts = [element_function(e) for e in nonlinear.elements]
    if not parts:
        parts = [lambda d, s: 0.0]
    g = parts[0] if len(parts) == 1 else (lambda d, s: sum(p(d, s) for p in parts))
    amplitude = 0.0 if force is None else float(force.amplitude[0])
    omega = 0.0 if force is None else float(force.omega)
    phase = 0.0 if force is None else float(force.phase)
    cos, inv_m = math.cos, 1.0 / m

    def accel(t, x, v):
        return (amplitude * cos(omega * t + phase) - c * v - k * x - g(x, v)) * inv_m

    return accel


def _run(advance, y0: np.ndarray, h: float, n_steps: int) -> np.ndarray:
    """States of ``n_steps`` of ``advance(t, x, v) -> (x, v)`` from each column of ``y0``."""
    out = np.full((2, n_steps + 1, y0.shape[1]), np.nan)
    isfinite = math.isfinite
    for column in range(y0.shape[1]):
        x, v = float(y0[0, column]), float(y0[1, column])
        xs, vs = [x], [v]
        try:
            for step in range(n_steps):
                x, v = advance(step * h, x, v)
                if not (isfinite(x) and isfinite(v)):
                    break
                xs.append(x)
                vs.append(v)
        except OverflowError:  # a float power overflowed: the state is no longer finite
            pass
        out[0, : len(xs), column] = xs
        out[1, : len(vs), column] = vs
    return out


def semi_implicit_run(
    name: str,
    system: LinearSystem,
    force: HarmonicForce | None,
    nonlinear: NonlinearForces,
    y0: np.ndarray,
    h: float,
    n_steps: int,
) -> np.ndarray | None:
    """``euler-cromer``, or ``verlet`` without velocity-dependent forces (then explicit),
    on floats: states (2, n_steps + 1, m); ``None`` for any other case."""
    accel = acceleration(system, force, nonlinear)
    half = 0.5 * h
    if name == "euler-cromer":

        def advance(t, x, v):
            v = v + h * accel(t, x, v)
            return x + h * v, v

    elif name == "verlet" and system.C[0, 0] == 0 and nonlinear.velocity_free:

        def advance(t, x, v):
            a0 = accel(t, x, v)
            x1 = x + h * v + half * h * a0
            return x1, v + half * (a0 + accel(t + h, x1, v))

    else:
        return None
    return _run(advance, y0, h, n_steps)


def rk_run(
    tableau: ButcherTableau,
    system: LinearSystem,
    force: HarmonicForce | None,
    nonlinear: NonlinearForces,
    y0: np.ndarray,
    h: float,
    n_steps: int,
) -> np.ndarray:
    """States of ``n_steps`` steps of ``tableau`` from each column of ``y0`` (2, m): shape
    (2, n_steps + 1, m); ``nan`` after the first non-finite state."""
    accel = acceleration(system, force, nonlinear)
    stages = [
        (ci * h, [(j, aij * h) for j, aij in enumerate(ai) if aij])
        for ai, ci in zip(tableau.a, tableau.c)
    ]
    weights = [(i, bi * h) for i, bi in enumerate(tableau.b) if bi]

    def advance(t, x, v):
        kx, kv = [], []
        for dt, row in stages:
            xi, vi = x, v
            for j, w in row:
                xi += w * kx[j]
                vi += w * kv[j]
            kx.append(vi)
            kv.append(accel(t + dt, xi, vi))
        for i, w in weights:
            x += w * kx[i]
            v += w * kv[i]
        return x, v

    return _run(advance, y0, h, n_steps)

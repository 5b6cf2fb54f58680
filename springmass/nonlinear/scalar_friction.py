"""Newmark and Verlet on a 1-DOF system with Coulomb friction, on Python floats.

The steps of :mod:`.friction_step` (stick or slip decided per step, the step split at a
reversal) for ``m x'' + c x' + k x + F sign(x') = f(t)`` with friction the only nonlinear
force: every mode's step is then one division, in closed form, where the array step pays
numpy's per-call cost on (1, 1) matrices. The numbers are those of the array step up to
rounding (the same operations).
"""

from __future__ import annotations

import math

import numpy as np

from ..integrators.second_order import NEWMARK_BETA, NEWMARK_GAMMA
from ..system import HarmonicForce, LinearSystem
from .forces import CoulombFriction, NonlinearForces
from .friction_step import MAX_SWITCHES, SPLIT_EDGE, STUCK_SPEED
from .scalar import _run


def applies(system: LinearSystem, force, nonlinear: NonlinearForces, name: str) -> bool:
    """Whether this path serves the run: ``newmark`` or ``verlet``, one DOF, no force or a
    harmonic one, and Coulomb friction the only nonlinear force."""
    return (
        name in ("newmark", "verlet")
        and system.n_dof == 1
        and (force is None or isinstance(force, HarmonicForce))
        and bool(nonlinear.elements)
        and all(isinstance(e, CoulombFriction) for e in nonlinear.elements)
    )


def _sign(a: float) -> float:
    return 1.0 if a > 0 else (-1.0 if a < 0 else 0.0)


def run(
    name: str,
    system: LinearSystem,
    force: HarmonicForce | None,
    nonlinear: NonlinearForces,
    y0: np.ndarray,
    h: float,
    n_steps: int,
) -> np.ndarray:
    """States (2, n_steps + 1, m) of ``name`` from each column of ``y0`` (2, m)."""
    m, c, k = (float(a[0, 0]) for a in (system.M, system.C, system.K))
    F = sum(e.force_level for e in nonlinear.elements)
    amplitude = 0.0 if force is None else float(force.amplitude[0])
    omega = 0.0 if force is None else float(force.omega)
    phase = 0.0 if force is None else float(force.phase)
    beta, gamma = NEWMARK_BETA, NEWMARK_GAMMA

    def load(t):
        return amplitude * math.cos(omega * t + phase)

    def start_accel(t, x, v, h, held):
        base = c * v + k * x - load(t)
        scale = max(abs(v), h * abs(base) / m)
        if not (held or abs(v) <= STUCK_SPEED * scale):
            return -(base + F * _sign(v)) / m
        if abs(base) <= F:  # held: the friction takes the whole force
            return 0.0
        return -(base - F * _sign(base)) / m  # slides from rest, with the net force

    def column(t, x, v, h, held, switches):
        """``(x1, v1, ok, first, last)`` of one step (modes 0 stuck, else a sign)."""
        a0 = start_accel(t, x, v, h, held)
        stuck = held or abs(v) <= STUCK_SPEED * max(abs(v), h * abs(a0))
        mode = first = 0.0 if stuck else _sign(v)
        f1 = load(t + h)
        if name == "newmark":
            xp = x + h * v + (0.5 - beta) * h * h * a0
            vp = v + (1.0 - gamma) * h * a0
            m_eff = m + gamma * h * c + beta * h * h * k
            rhs = f1 - c * vp - k * xp
        else:
            x1 = x + h * v + 0.5 * h * h * a0
            m_eff = m + 0.5 * h * c
            rhs = m * v + 0.5 * h * (m * a0 + f1 - k * x1)
        for _ in range(switches + 1):
            if name == "newmark":
                if mode == 0:
                    a1 = -vp / (gamma * h)
                    lam = rhs - m_eff * a1
                else:
                    a1 = (rhs - mode * F) / m_eff
                v1 = vp + gamma * h * a1
                x1 = xp + beta * h * h * a1
            else:
                if mode == 0:
                    v1, lam = 0.0, 2.0 * rhs / h
                else:
                    v1 = (rhs - 0.5 * h * mode * F) / m_eff
            if mode == 0:
                new = _sign(lam) if abs(lam) > F else 0.0
            else:
                new = 0.0 if mode * v1 < 0 else mode
            if new == mode or switches == 0:
                return x1, v1, True, first, mode
            mode = new
        return x1, v1, False, first, mode

    def advance(t, x, v, h, held=False, split=True):
        x1, v1, _, first, last = column(t, x, v, h, held, MAX_SWITCHES)
        if not split or first == 0 or last == first:
            return x1, v1
        _, v_trial, *_ = column(t, x, v, h, held, 0)
        if not v * v_trial < 0:
            return x1, v1
        tau = v / (v - v_trial)
        if not SPLIT_EDGE < tau < 1 - SPLIT_EDGE:
            return x1, v1
        xa, va = advance(t, x, v, tau * h, held, False)
        return advance(t + tau * h, xa, va, (1 - tau) * h, True, False)

    def step(t, x, v):
        return advance(t, x, v, h)

    return _run(step, y0, h, n_steps)

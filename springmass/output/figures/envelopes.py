"""The exact envelopes a displacement figure draws dotted, ``+/- A(t)``, for a linear 1-DOF
run where one is known in closed form (and only there):

free decay
    No load, underdamped: ``x = A0 exp(-zeta omega_n t) cos(omega_d t - psi)``, so
    ``A(t) = A0 exp(-zeta omega_n t)``, ``A0 = sqrt(x0^2 + ((v0 + zeta omega_n x0) / omega_d)^2)``.
beats
    Undamped, at rest at ``t = 0``, forced by ``F cos(omega t)`` (phase 0 or pi) with
    ``0 < omega != omega_n``: ``x = 2F / (k (1 - r^2)) sin((omega_n - omega) t / 2)
    sin((omega_n + omega) t / 2)``, ``r = omega / omega_n``, so
    ``A(t) = 2F / (k |1 - r^2|) |sin((omega_n - omega) t / 2)|``, touched where the fast
    factor is +/- 1.
resonance
    The same at ``omega = omega_n`` (to 1e-12): ``x = F t sin(omega_n t) / (2 m omega_n)``,
    so ``A(t) = F t / (2 m omega_n)``.

Damping, a phase other than 0 or pi (a sine from rest adds a free term that is not a beat),
a start away from rest, a constant load (``omega = 0``), any other load, several DOF or a
nonlinear force: no envelope (the curve would not be exact).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ...system import HarmonicForce

if TYPE_CHECKING:
    from ...results import TimeSeries

__all__ = ["RESONANT", "envelope"]

#: ``|omega - omega_n| <= RESONANT omega_n`` is resonance (the beat formula's limit).
RESONANT = 1e-12


def envelope(ts: TimeSeries, i: int) -> tuple[np.ndarray, str] | None:
    """``(A, label)``: the exact envelope ``A(t)`` [m], shape (k,), of initial state ``i`` of
    ``ts`` and its legend text, or ``None`` where none is exact (see the module docstring)."""
    if ts.n_dof != 1 or ts.nonlinear is not None:
        return None
    if ts.force is None:
        return _free_decay(ts, i)
    return _forced_from_rest(ts, i)


def _free_decay(ts: TimeSeries, i: int) -> tuple[np.ndarray, str] | None:
    if ts.modes.regimes[0] != "underdamped":
        return None
    zeta = float(ts.modes.damping_ratios[0])
    omega_n = float(ts.modes.natural_frequencies[0])
    omega_d = float(ts.modes.damped_frequencies[0])
    x0, v0 = float(ts.x_exact[i, 0, 0]), float(ts.v_exact[i, 0, 0])
    amplitude = np.hypot(x0, (v0 + zeta * omega_n * x0) / omega_d)
    return amplitude * np.exp(-zeta * omega_n * ts.t), "envelope ±A·exp(−ζωₙt)"


def _forced_from_rest(ts: TimeSeries, i: int) -> tuple[np.ndarray, str] | None:
    force = ts.force
    if not isinstance(force, HarmonicForce) or force.omega <= 0:
        return None
    if abs(math.sin(force.phase)) > 1e-12 or ts.system.C[0, 0] != 0:
        return None
    if ts.x_exact[i, 0, 0] != 0 or ts.v_exact[i, 0, 0] != 0:
        return None
    m, k = float(ts.system.M[0, 0]), float(ts.system.K[0, 0])
    if k <= 0:
        return None
    F, omega, omega_n = abs(float(force.amplitude[0])), float(force.omega), math.sqrt(k / m)
    if abs(omega - omega_n) <= RESONANT * omega_n:
        return F * ts.t / (2 * m * omega_n), "envelope ±F·t / (2mωₙ) (resonance)"
    r = omega / omega_n
    values = 2 * F / (k * abs(1 - r**2)) * np.abs(np.sin((omega_n - omega) * ts.t / 2))
    return values, "envelope ±2F/(k|1−r²|)·|sin((ωₙ−ω)t/2)| (beats)"

"""Closed-form free responses of two one-DOF nonlinear oscillators (the ``exact`` references).

Duffing, undamped, ``m x'' + k x + k3 x^3 = 0``, amplitude ``A`` (its largest ``|x|``, from
the energy ``k A^2/2 + k3 A^4/4 = E``):

- hardening (``k3 > 0``): ``x = A cn(omega t + u0 | p)``, ``omega^2 = (k + k3 A^2) / m``,
  ``p = k3 A^2 / (2 (k + k3 A^2))``, since ``cn'' = -(1 - 2p) cn - 2p cn^3``;
- softening (``k3 < 0``, ``A < sqrt(k / |k3|)``): ``x = A sn(omega t + u0 | p)`` with
  ``omega^2 = (k - |k3| A^2 / 2) / m``, ``p = |k3| A^2 / (2 k - |k3| A^2)``, since
  ``sn'' = -(1 + p) sn + 2p sn^3``: ``omega^2 (1 + p) = k / m`` and ``2 p omega^2 = |k3|
  A^2 / m``. (The cn form would need ``p < 0``, outside ``scipy.special.ellipj``'s range.)

Both have the period ``4 K(p) / omega``. Coulomb friction, ``m x'' + k x + F sign(x') = 0``:
each half cycle is a harmonic half-swing about ``-sign(x') F / k``, so the turning points
shrink by ``2F/k`` every half period ``pi / omega_n``, until one lies within ``|x| <= F/k``,
where the spring cannot overcome friction and the mass stays.
"""

from __future__ import annotations

import numpy as np


def duffing_amplitude(m: float, k: float, k3: float, x0: float, v0: float) -> float:
    """The amplitude ``A`` [m] of the free undamped Duffing motion through ``(x0, v0)``.

    Raises ``ValueError`` when a softening spring's energy reaches the top of its well
    (the motion escapes: no periodic solution).
    """
    E = 0.5 * m * v0 * v0 + 0.5 * k * x0 * x0 + 0.25 * k3 * x0**4
    if k3 == 0:
        return float(np.sqrt(2 * E / k)) if k > 0 else 0.0
    if k3 < 0 and E >= k * k / (4 * -k3):
        raise ValueError(
            f"the energy {E:.6g} J reaches the top of the softening spring's well "
            f"({k * k / (4 * -k3):.6g} J at |x| = sqrt(k/|k3|)): the motion escapes"
        )
    disc = k * k + 4 * k3 * E
    # A^2 = (-k + sqrt(k^2 + 4 k3 E)) / k3, written without the cancellation
    return float(np.sqrt(4 * E / (k + np.sqrt(disc)))) if E > 0 else 0.0


def duffing_parameters(m: float, k: float, k3: float, A: float) -> tuple[float, float]:
    """``(omega [rad/s], p)`` of the cn form (hardening, ``k3 >= 0``) or sn form (softening)."""
    if k3 >= 0:
        stiff = k + k3 * A * A
        return float(np.sqrt(stiff / m)), (k3 * A * A / (2 * stiff) if stiff > 0 else 0.0)
    soft = -k3 * A * A
    return float(np.sqrt((k - soft / 2) / m)), soft / (2 * k - soft)


def duffing_period(m: float, k: float, k3: float, A: float) -> float:
    """``4 K(p) / omega`` [s]: the period of the free undamped motion of amplitude ``A``."""
    from scipy.special import ellipk

    omega, p = duffing_parameters(m, k, k3, A)
    return float(4 * ellipk(p) / omega)


def duffing_free(
    m: float, k: float, k3: float, x0: float, v0: float, t: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``x(t)`` [m] and ``v(t)`` [m/s], shape like ``t`` [s], of ``m x'' + k x + k3 x^3 = 0``."""
    from scipy.special import ellipj, ellipk, ellipkinc

    t = np.asarray(t, dtype=float)
    A = duffing_amplitude(m, k, k3, x0, v0)
    if A == 0:
        return np.zeros_like(t), np.zeros_like(t)
    omega, p = duffing_parameters(m, k, k3, A)
    if k3 >= 0:
        # cos(phi) = x0 / A; sin(phi) from v0 = -A omega sin(phi) dn, dn^2 = 1 - p sin^2:
        # s = sin^2 solves p s^2 - s + q = 0, q = (v0 / (A omega))^2 (no arccos near 1)
        q = (v0 / (A * omega)) ** 2
        s = 2 * q / (1 + np.sqrt(max(1 - 4 * p * q, 0.0)))
        phi = np.arctan2(-np.sign(v0) * np.sqrt(s), x0 / A)
    else:
        dn = np.sqrt(1 - p * (x0 / A) ** 2)
        phi = np.arctan2(x0 / A, v0 / (A * omega * dn))
    u0 = float(ellipkinc(phi, p))
    u = np.mod(omega * t + u0, 4 * ellipk(p))  # ellipj is most accurate on one period
    sn, cn, dn, _ = ellipj(u, p)
    if k3 >= 0:
        return A * cn, -A * omega * sn * dn
    return A * sn, A * omega * cn * dn


def coulomb_free(
    m: float, k: float, F: float, x0: float, v0: float, t: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``x(t)`` [m] and ``v(t)`` [m/s], shape like ``t`` [s], of
    ``m x'' + k x + F sign(x') = 0`` (sticking when ``v = 0`` and ``|x| <= F/k``)."""
    t = np.asarray(t, dtype=float)
    omega, offset = np.sqrt(k / m), F / k
    sigma = np.sign(v0) if v0 != 0 else (-np.sign(x0) if abs(x0) > offset else 0.0)
    if sigma == 0:
        return np.full_like(t, x0), np.zeros_like(t)
    # the first swing, about c = -sigma F/k, until v = 0: y = x - c = R cos(omega s + psi)
    c = -sigma * offset
    y0 = x0 - c
    R = np.hypot(y0, v0 / omega)
    psi = np.arctan2(-v0 / omega, y0)
    if sigma > 0 and psi >= 0:  # at rest to the left of c: the half-swing from psi = -pi
        psi = -np.pi
    t1 = ((0.0 if sigma > 0 else np.pi) - psi) / omega
    x1 = c + (R if sigma > 0 else -R)  # the first turning point
    first = t < t1
    x = np.where(first, c + R * np.cos(omega * t + psi), 0.0)
    v = np.where(first, -R * omega * np.sin(omega * t + psi), 0.0)
    # later half swings: from rest at x_j = (-1)^j sign(x1) (|x1| - 2 j F/k), j = 0, 1, ...
    swings = max(int(np.ceil((abs(x1) - offset) / (2 * offset))), 0)  # swings before rest
    later = ~first
    tau = t[later] - t1
    j = np.minimum(np.floor(tau * omega / np.pi), swings).astype(np.int64)
    turning = np.sign(x1) * (-1.0) ** j * (abs(x1) - 2 * j * offset)
    centre = np.sign(turning) * offset
    s = tau - j * np.pi / omega
    moving = j < swings
    x[later] = np.where(moving, centre + (turning - centre) * np.cos(omega * s), turning)
    v[later] = np.where(moving, -(turning - centre) * omega * np.sin(omega * s), 0.0)
    return x, v

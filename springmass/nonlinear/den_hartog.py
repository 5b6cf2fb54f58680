"""Den Hartog's exact steady motion of a forced oscillator with Coulomb and viscous friction.

``m x'' + c x' + k x + F sign(x') = P cos(omega t + phi)`` (J. P. Den Hartog 1931, "Forced
vibrations with combined Coulomb and viscous friction", Trans. ASME APM-53-9): the motion
without stops is symmetric, ``x(t + T/2) = -x(t)``, with one velocity reversal per half
period. Take ``t = 0`` at the reversal where ``x = -X``, ``x' = 0``; on ``(0, T/2)`` the
mass slides forward and the equation is linear with the constant force ``-F``. With ``A``
and ``psi`` the linear response's amplitude and phase lag, ``alpha = phi - psi``,
``e = (-F / k, 0)`` and ``Phi`` the free motion's transition matrix over ``T/2``, the
state conditions ``s(0) = -(X, 0)``, ``s(T/2) = (X, 0)`` give

    (X, 0) = -A (cos alpha, -omega sin alpha) + w,   w = (I + Phi)^-1 (I - Phi) e,

so ``sin alpha = -w_2 / (A omega)`` and ``X = w_1 + sqrt(A^2 - (w_2 / omega)^2)``. Without
viscous damping ``w = (0, -omega_n tan(pi / 2 r) F / k)`` (``r = omega / omega_n``), which is
Den Hartog's ``X / (P / k) = sqrt(1 / (1 - r^2)^2 - (F U / P)^2)``, ``U = tan(pi / 2r) / r``.

The motion is a valid one only where the mass does not stick: the velocity stays positive
on ``(0, T/2)`` and at the reversal the spring and load overcome friction; otherwise
``ValueError``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm


@dataclass(frozen=True)
class DenHartogMotion:
    """One steady period (see the module docstring).

    Attributes
    ----------
    amplitude : float
        ``X`` [m], the largest displacement (at the velocity reversals).
    phase : float
        ``phi`` [rad]: the load is ``P cos(omega t + phi)`` with ``t = 0`` at ``x = -X``.
    omega : float
        [rad/s].
    """

    amplitude: float
    phase: float
    omega: float
    _state: tuple

    def displacement(self, t: np.ndarray) -> np.ndarray:
        """``x(t)`` [m] at times ``t`` [s] (any shape), from the reversal at ``x = -X``."""
        t = np.asarray(t, dtype=float)
        half = np.pi / self.omega
        k = np.floor(t / half)
        tau = t - k * half
        sign = np.where(np.mod(k, 2) == 0, 1.0, -1.0)
        return sign * self._half(tau)

    def _half(self, tau):
        a, w, A, alpha, F_k, X = self._state  # system matrix, omega, A, alpha, F / k, X
        out = np.empty(np.shape(tau))
        flat = np.ravel(tau)
        start = np.array([-X - (A * np.cos(alpha) - F_k), A * w * np.sin(alpha)])
        lam, V = np.linalg.eig(a)  # distinct roots unless critically damped
        if abs(lam[0] - lam[1]) > 1e-9 * abs(lam).max():
            coeff = np.linalg.solve(V, start.astype(complex))
            homogeneous = (np.exp(np.outer(flat, lam)) * (V[0] * coeff)).sum(axis=1).real
        else:
            homogeneous = np.array([expm(a * s)[0] @ start for s in flat])
        out.flat[:] = homogeneous + A * np.cos(w * flat + alpha) - F_k
        return out


def den_hartog(
    mass: float, damping: float, stiffness: float, friction: float, force: float, omega: float
) -> DenHartogMotion:
    """The steady motion without stops of ``m x'' + c x' + k x + F sign(x') = P cos``.

    Parameters
    ----------
    mass, damping, stiffness : float
        ``m`` [kg] > 0, ``c`` [N s/m] >= 0, ``k`` [N/m] > 0.
    friction, force : float
        ``F`` [N] >= 0 and ``P`` [N] > 0.
    omega : float
        [rad/s] > 0.

    Raises
    ------
    ValueError
        Where that motion does not exist (friction too strong for it) or would stick.
    """
    m, c, k, F, P, w = (float(v) for v in (mass, damping, stiffness, friction, force, omega))
    if m <= 0 or k <= 0 or c < 0 or F < 0 or P <= 0 or w <= 0:
        raise ValueError("need mass, stiffness, force, omega > 0 and damping, friction >= 0")
    a = np.array([[0.0, 1.0], [-k / m, -c / m]])
    Phi = expm(a * np.pi / w)
    e = np.array([-F / k, 0.0])
    wv = np.linalg.solve(np.eye(2) + Phi, (np.eye(2) - Phi) @ e)
    A = P / np.hypot(k - m * w**2, c * w)
    psi = np.arctan2(c * w, k - m * w**2)
    s = -wv[1] / (A * w)
    if abs(s) > 1:
        raise ValueError(f"no motion without stops at omega = {w:g} rad/s (friction too strong)")
    alpha = np.pi - np.arcsin(s)  # cos alpha < 0: the branch that tends to A as F -> 0
    X = wv[0] - A * np.cos(alpha)
    motion = DenHartogMotion(float(X), float(alpha + psi), w, (a, w, A, alpha, F / k, X))
    tau = np.linspace(0, np.pi / w, 401)[1:-1]
    x = motion._half(tau)
    if not (X > 0 and np.all(np.diff(x) > 0)):
        raise ValueError(f"the motion without stops at omega = {w:g} rad/s would stick")
    # at the reversal the mass must start sliding forward: m x''(0+) > 0
    if P * np.cos(alpha + psi) + k * X - F <= 0:
        raise ValueError(f"the mass sticks at its reversals at omega = {w:g} rad/s")
    return motion

"""The problem a fixed-step method advances: ``M x'' + C x' + K x = f(t)`` in column form.

States are stacked as columns: ``y`` has shape ``(2n, m)`` for ``m`` trajectories advanced
together (``x = y[:n]``, ``v = y[n:]``), and forces have shape ``(n, m)`` or ``(n, 1)``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..system import LinearSystem


class LinearProblem:
    """A linear system with a force history, as the step functions see it.

    Parameters
    ----------
    system : LinearSystem
        ``M``, ``C``, ``K`` of shape (n, n).
    force : callable or None
        ``force(t) -> ndarray`` of shape (n, 1) or (n, m) [N] at time ``t`` [s]; ``None``
        for free vibration (the force terms are then skipped, not added as zeros).
    """

    def __init__(self, system: LinearSystem, force: Callable[[float], np.ndarray] | None):
        self.system = system
        self.n = system.n_dof
        self.M, self.C, self.K = system.M, system.C, system.K
        self.A, self.B = system.state_matrices()
        self.Minv = self.B[self.n :]
        self.force = force if force is not None else _no_force
        self.free = force is None
        self._factors: dict[tuple[float, float], tuple] = {}

    def rhs(self, t: float, y: np.ndarray) -> np.ndarray:
        """``y' = A y + B f(t)``, shape (2n, m)."""
        if self.free:
            return self.A @ y
        return self.A @ y + self.B @ self.force(t)

    def accel(self, t: float, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``a = M^-1 (f(t) - C v - K x)`` [m/s^2], shape (n, m)."""
        if self.free:
            return -(self.Minv @ (self.C @ v + self.K @ x))
        return self.Minv @ (self.force(t) - self.C @ v - self.K @ x)

    def solve_shifted(self, alpha: float, beta: float, rhs: np.ndarray) -> np.ndarray:
        """Solve ``(M + alpha C + beta K) u = rhs`` (the matrix factorised once per shift).

        The matrix is finite (checked once, when factorised); ``rhs`` is not checked, so an
        overflowed state gives a non-finite ``u`` that the step loop reports as divergence.
        """
        import scipy.linalg  # only implicit steps need it: a plain run does not import it

        key = (alpha, beta)
        if key not in self._factors:
            A = self.M + alpha * self.C + beta * self.K
            # A small matrix keeps its inverse: LAPACK's getrs on a 3 x 3 can wait
            # milliseconds for BLAS threads on a busy machine, a product takes microseconds.
            small = A.shape[0] <= SMALL_SOLVE
            self._factors[key] = np.linalg.inv(A) if small else scipy.linalg.lu_factor(A)
        factor = self._factors[key]
        if isinstance(factor, np.ndarray):
            return factor @ rhs
        return scipy.linalg.lu_solve(factor, rhs, check_finite=False)


#: Largest matrix ``M + alpha C + beta K`` an implicit step solves with its inverse (see
#: :meth:`LinearProblem.solve_shifted`): its error, like the LU solve's, is bounded by the
#: condition number of that symmetric positive definite matrix times the rounding unit.
SMALL_SOLVE = 32


def _no_force(t: float) -> float:
    return 0.0


def rotation(angle: float) -> np.ndarray:
    """``[[cos a, -sin a], [sin a, cos a]]``: advances ``[cos wt, sin wt]`` by ``a = w dt``."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s], [s, c]])


def harmonic_force(quadrature: np.ndarray, omega: float) -> Callable[[float], np.ndarray]:
    """``f(t) = Fc cos(omega t) + Fs sin(omega t)`` as a column, from ``quadrature = [Fc, Fs]``."""

    def force(t: float) -> np.ndarray:
        return quadrature @ np.array([[np.cos(omega * t)], [np.sin(omega * t)]])

    return force


def phasor_force(
    quadrature: np.ndarray, omega: float, z: np.ndarray
) -> Callable[[float], np.ndarray]:
    """Force ``[Fc, Fs] R(omega t) z`` for columns ``z = [cos wt0, sin wt0]`` at step start.

    With ``t`` measured from the start of a step, this is the same force as
    :func:`harmonic_force` but linear in ``z``: it is how a step function is turned into
    its one-step linear map.
    """

    def force(t: float) -> np.ndarray:
        return quadrature @ rotation(omega * t) @ z

    return force

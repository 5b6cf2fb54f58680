"""The problem a fixed-step method advances when the system has nonlinear forces.

``M x'' + C x' + K x + f_nl(x, x') = f(t)``, in the column layout of
:mod:`springmass.integrators.problem` (``y`` of shape (2n, m), forces (n, m)). The explicit
and semi-explicit step functions need only :meth:`NonlinearProblem.rhs` and
:meth:`~NonlinearProblem.accel`, so they run unchanged; the implicit ones are written again in
:mod:`.steps` with Newton iterations on the Jacobian, and :meth:`solve_shifted` (the linear
steps' one solve) refuses to be used, so that no linear shortcut runs on a nonlinear system.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..integrators.problem import LinearProblem
from ..system import LinearSystem
from .forces import NonlinearForces


class NonlinearProblem(LinearProblem):
    """A linear system, its nonlinear forces and a force history, as the steps see them.

    Parameters
    ----------
    system : LinearSystem
    force : callable or None
        ``force(t)`` of shape (n, 1) or (n, m) [N]; ``None`` for free vibration.
    nonlinear : NonlinearForces
        The elements added to the left side.

    Attributes
    ----------
    newton_failures : int
        Steps whose Newton iterations stopped short of the tolerance (see :mod:`.steps`).
    """

    def __init__(
        self,
        system: LinearSystem,
        force: Callable[[float], np.ndarray] | None,
        nonlinear: NonlinearForces,
    ):
        super().__init__(system, force)
        self.nonlinear = nonlinear
        self.newton_failures = 0

    def internal(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``C v + K x + f_nl(x, v)`` [N], shape (n, m), for columns ``x``, ``v``."""
        return self.C @ v + self.K @ x + self.nonlinear.force(x.T, v.T).T

    def accel(self, t: float, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``a = M^-1 (f(t) - C v - K x - f_nl(x, v))`` [m/s^2], shape (n, m)."""
        if self.free:
            return -(self.Minv @ self.internal(x, v))
        return self.Minv @ (self.force(t) - self.internal(x, v))

    def rhs(self, t: float, y: np.ndarray) -> np.ndarray:
        """``y' = [v; a]``, shape (2n, m)."""
        x, v = y[: self.n], y[self.n :]
        return np.concatenate((v, self.accel(t, x, v)))

    def solve_shifted(self, alpha: float, beta: float, rhs: np.ndarray) -> np.ndarray:
        raise NotImplementedError(
            "a linear implicit step cannot advance a nonlinear system; use its Newton form "
            "(springmass.nonlinear.steps)"
        )

"""Methods written on ``(x, v)`` rather than on the first-order state.

Each is one small step function ``step(p, t, y, h) -> y_next`` with ``y = [x; v]`` of shape
(2n, m). Damping makes the force depend on velocity; the velocity Verlet and Newmark steps
treat it implicitly (one linear solve with a matrix factorised once per step size), which
keeps their second order.
"""

from __future__ import annotations

import numpy as np

from .problem import LinearProblem


def _split(p: LinearProblem, y: np.ndarray):
    return y[: p.n], y[p.n :]


def euler_cromer_step(p: LinearProblem, t: float, y: np.ndarray, h: float) -> np.ndarray:
    """Semi-implicit Euler: ``v1 = v + h a(t, x, v)``, then ``x1 = x + h v1``. Order 1."""
    x, v = _split(p, y)
    v1 = v + h * p.accel(t, x, v)
    return np.concatenate((x + h * v1, v1))


def verlet_step(p: LinearProblem, t: float, y: np.ndarray, h: float) -> np.ndarray:
    """Velocity Verlet, order 2, with the damping force averaged over the step.

    ``x1 = x + h v + h^2/2 a0`` and ``v1 = v + h/2 (a0 + a1)`` where ``a1`` uses the *new*
    velocity: ``(M + h/2 C) v1 = M v + h/2 (M a0 + f(t + h) - K x1)``. With ``C = 0`` this is
    the textbook (symplectic) velocity Verlet; a stale velocity in ``a1`` would drop to order 1.
    """
    x, v = _split(p, y)
    a0 = p.accel(t, x, v)
    x1 = x + h * v + (0.5 * h * h) * a0
    rhs = p.M @ a0 + p.force(t + h) - p.K @ x1 - p.C @ v
    v1 = v + (0.5 * h) * p.solve_shifted(0.5 * h, 0.0, rhs)
    return np.concatenate((x1, v1))


NEWMARK_BETA = 0.25
NEWMARK_GAMMA = 0.5


def newmark_step(p: LinearProblem, t: float, y: np.ndarray, h: float) -> np.ndarray:
    """Newmark-beta, average acceleration (``beta = 1/4``, ``gamma = 1/2``). Order 2.

    Implicit and unconditionally stable for linear systems: ``a1`` solves
    ``(M + gamma h C + beta h^2 K) a1 = f(t + h) - C v* - K x*`` with the predictors
    ``x* = x + h v + (1/2 - beta) h^2 a0`` and ``v* = v + (1 - gamma) h a0``.
    """
    beta, gamma = NEWMARK_BETA, NEWMARK_GAMMA
    x, v = _split(p, y)
    a0 = p.accel(t, x, v)
    x_pred = x + h * v + ((0.5 - beta) * h * h) * a0
    v_pred = v + ((1.0 - gamma) * h) * a0
    rhs = p.force(t + h) - p.C @ v_pred - p.K @ x_pred
    a1 = p.solve_shifted(gamma * h, beta * h * h, rhs)
    return np.concatenate((x_pred + (beta * h * h) * a1, v_pred + (gamma * h) * a1))

"""The implicit fixed-step methods on a nonlinear system: Newton iterations on the Jacobian.

Newmark (average acceleration) solves for the new acceleration ``a1`` the residual
``R(a1) = M a1 + C v1 + K x1 + f_nl(x1, v1) - f(t + h)`` with ``x1 = x* + beta h^2 a1``,
``v1 = v* + gamma h a1``; its Jacobian is ``M + gamma h (C + dF/dv) + beta h^2 (K + dF/dx)``.
Velocity Verlet keeps its explicit position update and solves for the new velocity
``v1 = v + h/2 (a0 + a1(x1, v1))`` (one Newton solve when a force depends on velocity: the
damping averaged over the step, as in the linear step). Each trajectory (column) has its own
Jacobian; a step whose iterations do not reach the tolerance in :data:`~.newton.NEWTON_ITERATIONS`
keeps its last iterate and is counted in ``p.newton_failures``, which the run reports.

Coulomb friction's force is set-valued at zero sliding speed, where Newton's method has no
root to find: with friction elements each column's step decides stick or slip per element
(:mod:`.friction_step`), and so does the acceleration at the step's start (a stuck
element holds the acceleration along it at zero as long as its force stays within ``F``).
"""

from __future__ import annotations

import numpy as np

from ..integrators.second_order import NEWMARK_BETA, NEWMARK_GAMMA
from .friction_step import Friction
from .newton import NEWTON_ITERATIONS, NEWTON_RTOL
from .problem import NonlinearProblem


def _newton(p: NonlinearProblem, residual, jacobian, u: np.ndarray) -> np.ndarray:
    """Solve ``residual(u) = 0`` for columns ``u`` (n, m) from the guess ``u``."""
    for _ in range(NEWTON_ITERATIONS):
        R = residual(u)
        J = jacobian(u)  # (m, n, n)
        du = np.linalg.solve(J, R.T[..., None])[..., 0].T
        u = u - du
        scale = np.max(np.abs(u), initial=0.0)
        if not np.all(np.isfinite(du)):
            return u  # overflowed: the step loop reports the divergence
        if np.max(np.abs(du), initial=0.0) <= NEWTON_RTOL * scale or scale == 0.0:
            return u
    p.newton_failures += 1
    return u


def newmark_step(p: NonlinearProblem, t: float, y: np.ndarray, h: float) -> np.ndarray:
    """Newmark-beta, average acceleration, order 2, with Newton iterations for ``a1``."""
    beta, gamma = NEWMARK_BETA, NEWMARK_GAMMA
    n = p.n
    x, v = y[:n], y[n:]
    fr = Friction.of(p)
    if fr is not None:
        return fr.step("newmark", p, t, y, h)
    a0 = p.accel(t, x, v)
    x_pred = x + h * v + ((0.5 - beta) * h * h) * a0
    v_pred = v + ((1.0 - gamma) * h) * a0
    f1 = p.force(t + h)

    def states(a1):
        return x_pred + (beta * h * h) * a1, v_pred + (gamma * h) * a1

    def residual(a1):
        x1, v1 = states(a1)
        return p.M @ a1 + p.internal(x1, v1) - f1

    def jacobian(a1):
        x1, v1 = states(a1)
        dx, dv = p.nonlinear.jacobian(x1.T, v1.T)
        return p.M + gamma * h * (p.C + dv) + beta * h * h * (p.K + dx)

    a1 = _newton(p, residual, jacobian, a0)
    x1, v1 = states(a1)
    return np.concatenate((x1, v1))


def verlet_step(p: NonlinearProblem, t: float, y: np.ndarray, h: float) -> np.ndarray:
    """Velocity Verlet, order 2: ``x1 = x + h v + h^2/2 a0``, then ``v1`` from
    ``M (v1 - v) = h/2 (M a0 + f(t + h) - C v1 - K x1 - f_nl(x1, v1))`` (Newton on ``v1``).
    Without forces that depend on velocity it is the explicit, symplectic step."""
    n = p.n
    x, v = y[:n], y[n:]
    fr = Friction.of(p)
    if fr is not None:
        return fr.step("verlet", p, t, y, h)
    a0 = p.accel(t, x, v)
    x1 = x + h * v + (0.5 * h * h) * a0
    f1 = p.force(t + h)
    if not np.any(p.C) and p.nonlinear.velocity_free:
        return np.concatenate((x1, v + (0.5 * h) * (a0 + p.accel(t + h, x1, v))))

    def residual(v1):
        return p.M @ (v1 - v) - (0.5 * h) * (p.M @ a0 + f1 - p.internal(x1, v1))

    def jacobian(v1):
        _, dv = p.nonlinear.jacobian(x1.T, v1.T)
        return p.M + (0.5 * h) * (p.C + dv)

    v1 = _newton(p, residual, jacobian, v + h * a0)
    return np.concatenate((x1, v1))


#: The nonlinear form of each registry method that does not run on ``rhs``/``accel`` alone.
IMPLICIT_STEPS = {"newmark": newmark_step, "verlet": verlet_step}

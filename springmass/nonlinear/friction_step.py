"""Coulomb friction inside an implicit step: stick or slip, decided per element.

An implicit step (Newmark, or Verlet's velocity solve) finds an unknown ``u`` (n,) from a
residual ``R(u) + w sum_e lambda_e b_e = 0`` in which every friction element ``e`` (direction
``b_e``, level ``F_e``) adds its force ``lambda_e`` times a weight ``w``, and its sliding
speed at the step's end is affine in ``u``: ``s_e = b_e . (v_off + alpha u)``. Friction's
force is set-valued at ``s = 0``, so Newton's method on ``F sign(s)`` has no root to find
while an element sticks. Instead each element is given a mode, and the step is solved for
that mode (the predictor), then checked (the corrector):

- stick: ``s_e = 0`` is a constraint and ``lambda_e`` its multiplier, solved with ``u``;
  kept while ``|lambda_e| <= F_e``, else the element slides with ``sign(lambda_e)``;
- slide with sign ``sigma``: ``lambda_e = sigma F_e``; kept while ``sigma s_e >= 0``, else
  the element sticks.

The first modes are those of the step's start (stuck when ``s`` is below
:data:`STUCK_SPEED` of the step's speed scale); the modes are switched until they are consistent,
at most :data:`MAX_SWITCHES` times (the step then keeps its last solution and counts a
failure). With one element and an otherwise linear system each mode costs one linear
solve: sticking costs what sliding does, where the Newton form spent its 30 iterations.

A sliding element whose speed changes sign inside a step would otherwise carry the wrong
force for part of it, an error of order ``h`` in the velocity at every reversal; the step is
therefore split where the speed of the step continued in its first modes crosses zero
(linear interpolation between the step's ends), and the rest of the step starts from that
element held, deciding stick or slip anew: the method keeps its order 2 through
reversals and stops.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .newton import NEWTON_ITERATIONS, NEWTON_RTOL

#: A sliding speed below this fraction of the step's speed scale counts as stuck.
STUCK_SPEED = 1e-12
#: Mode switches per step at most.
MAX_SWITCHES = 8
#: A switch this near a step's ends (fraction of the step) is not split off.
SPLIT_EDGE = 1e-6


def stuck_at(s: np.ndarray, speed_scale: float) -> np.ndarray:
    """Which sliding speeds ``s`` (k,) [m/s] count as stuck: ``|s| <= STUCK_SPEED x
    speed_scale`` (a stuck element's speed is zero to rounding)."""
    return np.abs(s) <= STUCK_SPEED * speed_scale


def solve_with_friction(
    residual: Callable[[np.ndarray], np.ndarray],
    jacobian: Callable[[np.ndarray], np.ndarray],
    u: np.ndarray,
    B: np.ndarray,
    levels: np.ndarray,
    weight: float,
    v_off: np.ndarray,
    alpha: float,
    s_start: np.ndarray,
    stuck: np.ndarray,
    newton: Callable,
    max_switches: int = 8,
) -> tuple[np.ndarray, bool, np.ndarray, np.ndarray]:
    """``(u, consistent, first modes, last modes)`` of one column (see the module
    docstring; a mode is 0 stuck, else the sign of the sliding speed).

    Parameters
    ----------
    residual, jacobian
        ``R(u)`` (n,) and ``dR/du`` (n, n) of the step without its friction elements.
    u : ndarray, shape (n,)
        The first guess.
    B : ndarray, shape (k, n)
        The friction elements' directions ``b_e``.
    levels : ndarray, shape (k,)
        ``F_e`` [N].
    weight, v_off, alpha
        ``w``, ``v_off`` (n,) and ``alpha`` of the module docstring.
    s_start : ndarray, shape (k,)
        The sliding speeds at the step's start [m/s] (the first modes).
    stuck : ndarray, shape (k,), bool
        Which elements are stuck at the step's start (see :func:`stuck_at`).
    newton
        ``newton(R, J, z) -> (z, converged)`` on the augmented unknown ``z = [u, lambda]``.
    max_switches : int
        Mode switches at most (0: the first modes are kept, consistent or not).
    """
    n, k = u.size, levels.size
    mode = np.where(stuck, 0.0, np.sign(s_start))
    first = mode.copy()
    lam = np.zeros(k)
    for _ in range(max_switches + 1):
        stuck = np.flatnonzero(mode == 0)
        sliding = mode * levels
        Bs = B[stuck]

        def r(z, Bs=Bs, stuck=stuck, sliding=sliding):
            uu, mult = z[:n], z[n:]
            force = sliding.copy()
            force[stuck] = mult
            out = residual(uu) + weight * (B.T @ force)
            return np.concatenate((out, Bs @ (v_off + alpha * uu)))

        def j(z, Bs=Bs):
            top = np.hstack((jacobian(z[:n]), weight * Bs.T))
            bottom = np.hstack((alpha * Bs, np.zeros((Bs.shape[0], Bs.shape[0]))))
            return np.vstack((top, bottom))

        z, converged = newton(r, j, np.concatenate((u, lam[stuck])))
        u = z[:n]
        lam = np.zeros(k)
        lam[stuck] = z[n:]
        s = B @ (v_off + alpha * u)
        new = mode.copy()
        for e in range(k):
            if mode[e] == 0 and abs(lam[e]) > levels[e]:
                new[e] = np.sign(lam[e])
            elif mode[e] != 0 and mode[e] * s[e] < 0:
                new[e] = 0.0
        if np.array_equal(new, mode) or max_switches == 0:
            return u, converged, first, mode
        mode = new
        lam = np.where(mode == 0, np.clip(lam, -levels, levels), 0.0)
    return u, False, first, mode


class Friction:
    """A problem's Coulomb elements, apart from its other forces (built once per run), and
    the implicit steps (``newmark``, ``verlet``) with them, column by column."""

    def __init__(self, p):
        from .forces import CoulombFriction, NonlinearForces

        elements = p.nonlinear.of_type(CoulombFriction)
        self.B = np.array([e.b for e in elements])
        self.levels = np.array([e.force_level for e in elements])
        others = tuple(e for e in p.nonlinear.elements if not isinstance(e, CoulombFriction))
        self.smooth = NonlinearForces(p.n, others)
        self.affine = not others  # then every mode's step is one linear solve

    @staticmethod
    def of(p) -> Friction | None:
        """The friction of problem ``p`` (cached on it); ``None`` without friction."""
        from .forces import CoulombFriction

        cached = p.__dict__.get("_friction", False)
        if cached is False:
            cached = Friction(p) if p.nonlinear.of_type(CoulombFriction) else None
            p._friction = cached
        return cached

    def _internal(self, p, x, v):
        """``C v + K x +`` the smooth forces, of one column ``x``, ``v`` (n,) [N]."""
        return p.C @ v + p.K @ x + self.smooth.force(x, v)

    def _newton(self, r, j, z):
        for _ in range(NEWTON_ITERATIONS):
            dz = np.linalg.solve(j(z), r(z))
            z = z - dz
            scale = np.max(np.abs(z), initial=0.0)
            if self.affine or not np.all(np.isfinite(dz)):
                return z, True  # an overflow is the step loop's to report
            if np.max(np.abs(dz), initial=0.0) <= NEWTON_RTOL * scale or scale == 0.0:
                return z, True
        return z, False

    def _force(self, p, t, j):
        return np.zeros(p.n) if p.free else np.broadcast_to(p.force(t), (p.n, j + 1))[:, j]

    def _held(self, v, a, h, held):
        s = self.B @ v
        scale = max(float(np.max(np.abs(v))), h * float(np.max(np.abs(a))))
        stuck = stuck_at(s, scale)
        return s, stuck if held is None else stuck | held

    def _start_accel(self, p, t, x, v, h, j, held):
        """The acceleration at the step's start (n,): sliding elements at their level,
        stuck ones (or ``held``) holding ``b . a = 0`` while they can."""
        base = self._internal(p, x, v) - self._force(p, t, j)
        a_free = -(p.Minv @ base)
        s, stuck = self._held(v, a_free, h, held)
        rest = base + self.B.T @ np.where(stuck, 0.0, self.levels * np.sign(s))
        if not stuck.any():
            return -(p.Minv @ rest)
        sub = np.flatnonzero(stuck)
        a, *_ = solve_with_friction(
            lambda a: p.M @ a + rest,
            lambda a: p.M,
            a_free,
            self.B[sub],
            self.levels[sub],
            1.0,
            np.zeros(p.n),
            1.0,
            np.zeros(sub.size),
            np.ones(sub.size, dtype=bool),
            lambda r, jac, z: (z - np.linalg.solve(jac(z), r(z)), True),
        )
        return a

    def _column(self, kind, p, t, x, v, h, j, held, switches):
        """``(x1, v1, ok, first modes, last modes, s0)`` of one step of one column."""
        from ..integrators.second_order import NEWMARK_BETA as beta
        from ..integrators.second_order import NEWMARK_GAMMA as gamma

        a0 = self._start_accel(p, t, x, v, h, j, held)
        s0, stuck = self._held(v, a0, h, held)
        f1 = self._force(p, t + h, j)
        if kind == "newmark":
            xp = x + h * v + ((0.5 - beta) * h * h) * a0
            vp = v + ((1.0 - gamma) * h) * a0

            def residual(a1):
                return (
                    p.M @ a1 + self._internal(p, xp + beta * h * h * a1, vp + gamma * h * a1) - f1
                )

            def jacobian(a1):
                dx, dv = self.smooth.jacobian(xp + beta * h * h * a1, vp + gamma * h * a1)
                return p.M + gamma * h * (p.C + dv) + beta * h * h * (p.K + dx)

            a1, ok, first, last = solve_with_friction(
                residual,
                jacobian,
                a0,
                self.B,
                self.levels,
                1.0,
                vp,
                gamma * h,
                s0,
                stuck,
                self._newton,
                switches,
            )
            return xp + beta * h * h * a1, vp + gamma * h * a1, ok, first, last, s0
        x1 = x + h * v + (0.5 * h * h) * a0

        def residual(v1):
            return p.M @ (v1 - v) - (0.5 * h) * (p.M @ a0 + f1 - self._internal(p, x1, v1))

        def jacobian(v1):
            _, dv = self.smooth.jacobian(x1, v1)
            return p.M + (0.5 * h) * (p.C + dv)

        v1, ok, first, last = solve_with_friction(
            residual,
            jacobian,
            v + h * a0,
            self.B,
            self.levels,
            0.5 * h,
            np.zeros(p.n),
            1.0,
            s0,
            stuck,
            self._newton,
            switches,
        )
        return x1, v1, ok, first, last, s0

    def _advance(self, kind, p, t, x, v, h, j, held=None, split=True):
        """One step of one column, split at a sliding element's reversal (see the module
        docstring): ``(x1, v1, ok)``."""
        x1, v1, ok, first, last, s0 = self._column(kind, p, t, x, v, h, j, held, MAX_SWITCHES)
        changed = (first != 0) & (last != first)
        if not split or not changed.any():
            return x1, v1, ok
        _, v_trial, *_ = self._column(kind, p, t, x, v, h, j, held, 0)
        st = self.B @ v_trial
        crossing = changed & (s0 * st < 0)
        if not crossing.any():
            return x1, v1, ok
        theta = np.where(crossing, s0 / np.where(crossing, s0 - st, 1.0), np.inf)
        tau = float(theta.min())
        if not SPLIT_EDGE < tau < 1 - SPLIT_EDGE:
            return x1, v1, ok
        xa, va, ok_a = self._advance(kind, p, t, x, v, tau * h, j, held, split=False)
        hold = theta == tau if held is None else (theta == tau) | held
        xb, vb, ok_b = self._advance(kind, p, t + tau * h, xa, va, (1 - tau) * h, j, hold, False)
        return xb, vb, ok_a and ok_b

    def step(self, kind: str, p, t: float, y: np.ndarray, h: float) -> np.ndarray:
        """One ``kind`` step (``"newmark"`` or ``"verlet"``) of every column of ``y``
        (2n, m); a column whose modes did not settle counts in ``p.newton_failures``."""
        n = p.n
        out = np.empty_like(y)
        for j in range(y.shape[1]):
            x1, v1, ok = self._advance(kind, p, t, y[:n, j], y[n:, j], h, j)
            out[:n, j], out[n:, j] = x1, v1
            if not ok:
                p.newton_failures += 1
        return out

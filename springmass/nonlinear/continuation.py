"""Pseudo-arclength continuation of the harmonic-balance solutions in ``omega``.

The curve ``R(z, omega) = 0`` is followed in scaled coordinates ``y = (z / z_ref,
omega / omega_ref)`` (``omega_ref`` the width of the frequency range, ``z_ref`` the largest
linear response over it), so that a step of length ``s`` means the same on both axes. Each
step predicts along the cubic through the last two points and their unit tangents ``t``
(the null vector of ``dR/dy``, oriented like the previous one; the first step along ``t``
alone), which errs by ``O(s^4)`` where the tangent errs by ``O(s^2)``, so that one Newton
correction mostly suffices, and corrects by Newton's method on ``R = 0`` with the
hyperplane ``t . (y - y_i) = s`` (Keller): the bordered Jacobian stays regular through
turning points, where ``omega`` reverses and the unstable branch of an S-curve is traced.
The step grows after easy corrections and is halved after a failed one or when the tangent
turns by more than ``max_angle``; the number of points is bounded and the last point is
solved exactly at the end of the range.

A turning point (fold) lies where the tangent's ``omega`` component changes sign between two
points; it is refined by Brent's method on that component along the same hyperplane family.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.optimize import brentq

from .harmonic_balance import HarmonicBalance, Linearization, NotConverged

#: The bound on points, checked before any work.
MAX_POINTS = 100_000


@dataclass(frozen=True)
class Settings:
    """Step control of :func:`follow` (scaled arclength units; see the module docstring).

    Attributes
    ----------
    max_points : int
        Points at most, including the first and the last.
    step, step_min, step_max : float
        Initial, smallest and largest step.
    max_angle : float
        Largest turn of the tangent in one step [rad].
    tol : float
        Corrector tolerance ``|R| <= tol |F|``.
    max_iter : int
        Corrector iterations per attempt.
    """

    max_points: int = 200
    step: float = 0.01
    step_min: float = 1e-7
    step_max: float = 0.05
    max_angle: float = 0.25
    tol: float = 1e-11
    max_iter: int = 8

    def __post_init__(self):
        if not isinstance(self.max_points, (int, np.integer)) or not (
            2 <= self.max_points <= MAX_POINTS
        ):
            raise ValueError(f"`max_points` must be a whole number in 2..{MAX_POINTS}")
        if not 0 < self.step_min <= self.step <= self.step_max:
            raise ValueError("steps must satisfy 0 < `step_min` <= `step` <= `step_max`")
        if not 0 < self.max_angle < np.pi / 2:
            raise ValueError("`max_angle` must be in (0, pi/2) rad")
        if not 0 < self.tol < 1e-2:
            raise ValueError("`tol` must be in (0, 1e-2)")


@dataclass(frozen=True)
class Path:
    """The points of one continuation, in order along the curve.

    Attributes
    ----------
    omega : ndarray, shape (k,)
        [rad/s]; not monotonic through turning points.
    z : ndarray, shape (k, m n)
        Harmonic-balance coefficients [m].
    tangent : ndarray, shape (k, m n + 1)
        Unit tangents in scaled coordinates; the last entry is the ``omega`` component.
    folds : tuple of (int, ndarray, float)
        Each refined turning point: index ``i`` (it lies between points ``i`` and
        ``i + 1``), its ``z`` and its ``omega`` [rad/s].
    complete : bool
        Whether the end of the range was reached.
    reason : str
        Why the continuation stopped.
    observed : tuple
        ``at_point``'s value at each point (empty without ``at_point``; see :func:`follow`).
    """

    omega: np.ndarray
    z: np.ndarray
    tangent: np.ndarray
    folds: tuple
    complete: bool
    reason: str
    observed: tuple = ()


class _Scaled:
    """``R`` and its bordered Newton steps in scaled coordinates ``y``."""

    def __init__(
        self, problem: HarmonicBalance, z_ref: float, omega_ref: float, tol: float, hill: bool
    ):
        self.problem, self.tol, self.hill = problem, tol, hill
        self.scale = np.append(np.full(problem.size, z_ref), omega_ref)
        self.r = problem.residual_scale

    def point(self, y):
        return y[:-1] * self.scale[:-1], float(y[-1] * self.scale[-1])

    def jacobian(self, y):
        """``R / |F|``, ``dR/dy / |F|`` and the :class:`Linearization` at ``y``."""
        z, omega = self.point(y)
        lin = self.problem.linearize(z, omega, hill=self.hill)
        J = np.column_stack((lin.jacobian, lin.omega_derivative)) * self.scale / self.r
        return lin.residual / self.r, J, lin

    def tangent(self, y, reference, J=None):
        """Unit null vector of ``dR/dy`` at ``y`` (``J`` when known), oriented along
        ``reference``."""
        if J is None:
            J = self.jacobian(y)[1]
        rhs = np.zeros(len(y))
        rhs[-1] = 1.0
        t = np.linalg.solve(np.vstack((J, reference)), rhs)
        return t / np.linalg.norm(t)

    def correct(self, y_pred, normal, offset, max_iter):
        """Newton on ``R(y) = 0``, ``normal . y = offset``: ``(y, iterations, dR/dy,
        linearization)``, or ``None`` when it fails."""
        y = y_pred.copy()
        bordered = np.empty((len(y), len(y)))
        bordered[-1] = normal
        for it in range(max_iter + 1):
            R, J, lin = self.jacobian(y)
            error = np.linalg.norm(R)
            if not np.isfinite(error) or y[-1] <= 0:
                return None
            h = normal @ y - offset
            if error <= self.tol and abs(h) <= 1e-12 * (1 + abs(offset)):
                return y, it, J, lin
            if it == max_iter:
                return None
            bordered[:-1] = J
            try:
                y = y - np.linalg.solve(bordered, np.append(R, h))
            except np.linalg.LinAlgError:
                return None
        return None


def _hermite(y0, t0, y1, t1, sigma):
    """The cubic through ``y0`` (slope ``t0``) and ``y1`` (slope ``t1``) in the arclength
    ``sigma`` from ``y0``, the chord ``|y1 - y0|`` standing for the arclength between them:
    an interpolant inside, a predictor beyond ``y1`` (error of order ``h^4``, where the
    tangent alone errs by ``h^2``)."""
    h = np.linalg.norm(y1 - y0)
    u = sigma / h
    h00, h10 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u
    h01, h11 = -2 * u**3 + 3 * u**2, u**3 - u**2
    return h00 * y0 + h10 * h * t0 + h01 * y1 + h11 * h * t1


def reference_amplitude(problem: HarmonicBalance, omega_start: float, omega_end: float) -> float:
    """``z_ref`` [m]: the largest linear response on 64 frequencies over the range."""
    grid = np.linspace(omega_start, omega_end, 64)
    norms = [np.linalg.norm(problem.linear_guess(w)) for w in grid]
    z_ref = max(norms)
    return z_ref if np.isfinite(z_ref) and z_ref > 0 else 1.0


def follow(
    problem: HarmonicBalance,
    omega_start: float,
    omega_end: float,
    settings: Settings | None = None,
    at_point: Callable[[np.ndarray, float, Linearization], Any] | None = None,
) -> Path:
    """Continue the periodic steady state from ``omega_start`` to ``omega_end`` [rad/s].

    The first point is Newton's solution at ``omega_start`` (from the linear response, else
    by a load ramp: :meth:`HarmonicBalance.solve_ramped`); the last
    is solved at exactly ``omega_end`` when the curve reaches it. ``omega_end`` may be below
    ``omega_start`` (a downward continuation). ``at_point(z, omega, linearization)`` is
    called on every point of the path (the linearization at the converged point, with its
    velocity operator: Hill's method needs nothing more) and its values are kept in
    :attr:`Path.observed`.

    Raises
    ------
    NotConverged
        When no periodic solution is found at ``omega_start``.
    """
    for name, w in (("omega_start", omega_start), ("omega_end", omega_end)):
        if not np.isfinite(w) or w <= 0:
            raise ValueError(f"`{name}` must be a finite number > 0; got {w}")
    if omega_start == omega_end:
        raise ValueError("`omega_end` must differ from `omega_start`")
    s = Settings() if settings is None else settings
    direction = float(np.sign(omega_end - omega_start))
    scaled = _Scaled(
        problem,
        reference_amplitude(problem, omega_start, omega_end),
        abs(omega_end - omega_start),
        s.tol,
        at_point is not None,
    )
    try:
        z0 = problem.solve_ramped(omega_start, tol=s.tol)
    except NotConverged as exc:
        if problem.has_friction:  # the sliding solution does not exist where it sticks
            raise NotConverged(
                f"{exc}; with Coulomb friction the motion may stick at this frequency "
                "(harmonic balance follows only motion that slides): start the range higher "
                "or lower the friction"
            ) from None
        raise
    why = problem.invalid(z0, omega_start)
    if why is not None:
        raise NotConverged(f"at the start of the range, omega = {omega_start:.6g} rad/s: {why}")
    y = np.append(z0 / scaled.scale[:-1], omega_start / scaled.scale[-1])
    e_omega = np.zeros(len(y))
    e_omega[-1] = direction
    _, J, lin = scaled.jacobian(y)
    t = scaled.tangent(y, e_omega, J)
    end = omega_end / scaled.scale[-1]
    ys, ts, observed = [y], [t], []

    def keep(y_new, t_new, lin_new):
        ys.append(y_new)
        ts.append(t_new)
        if at_point is not None:
            observed.append(at_point(*scaled.point(y_new), lin_new))

    if at_point is not None:
        observed.append(at_point(*scaled.point(y), lin))
    step, reason, complete = s.step, f"max_points ({s.max_points}) reached", False
    while len(ys) < s.max_points:
        if len(ys) > 1:  # the cubic through the last two points, onto the step's hyperplane
            guess = _hermite(ys[-2], ts[-2], y, t, np.linalg.norm(y - ys[-2]) + step)
            guess = guess + (step - t @ (guess - y)) * t
        else:
            guess = y + step * t
        found = scaled.correct(guess, t, t @ y + step, s.max_iter)
        if found is not None:
            y_new, iterations, J, lin = found
            t_new = scaled.tangent(y_new, t, J)
            if t_new @ t < np.cos(s.max_angle):
                found = None
        if found is None:
            step /= 2
            if step < s.step_min:
                omega = y[-1] * scaled.scale[-1]
                reason = f"step below step_min ({s.step_min:g}) at omega = {omega:.6g} rad/s"
                break
            continue
        why = problem.invalid(*scaled.point(y_new))
        if why is not None:
            reason = why
            break
        if direction * (y_new[-1] - end) >= 0:
            last = _solve_at(scaled, y, y_new, end, s)
            if last is not None and problem.invalid(*scaled.point(last[0])) is not None:
                reason = problem.invalid(*scaled.point(last[0]))
            elif last is not None:
                keep(last[0], scaled.tangent(last[0], t, last[2]), last[3])
                reason, complete = "end of range", True
            else:
                reason = "no solution at the end of the range"
            break
        keep(y_new, t_new, lin)
        if direction * (y_new[-1] - ys[0][-1]) < 0:
            reason = "the curve turned back below the start of the range"
            break
        y, t = y_new, t_new
        step = min(s.step_max, step * (2.0 if iterations <= 2 else 1.0 if iterations <= 4 else 0.5))
    Y, T = np.array(ys), np.array(ts)
    folds = (_refine_fold(scaled, i, Y, T, s) for i in _sign_changes(T[:, -1]))
    z, omega = Y[:, :-1] * scaled.scale[:-1], Y[:, -1] * scaled.scale[-1]
    folds = tuple(f for f in folds if f is not None)
    return Path(omega, z, T, folds, complete, reason, tuple(observed))


def _sign_changes(values: np.ndarray) -> list[int]:
    return [i for i in range(len(values) - 1) if values[i] * values[i + 1] < 0]


def _solve_at(scaled: _Scaled, y0, y1, end, s: Settings):
    """The point at scaled frequency ``end``, from the chord ``y0 -> y1`` crossing it."""
    fraction = (end - y0[-1]) / (y1[-1] - y0[-1])
    guess = y0 + fraction * (y1 - y0)
    normal = np.zeros(len(guess))
    normal[-1] = 1.0
    return scaled.correct(guess, normal, end, 4 * s.max_iter)


def _refine_fold(scaled: _Scaled, i: int, Y, T, s: Settings):
    """Turning point between points ``i`` and ``i + 1``: the zero of the tangent's ``omega``
    part, or ``None`` when the refinement loses the curve."""
    y0, t0, y1, t1 = Y[i], T[i], Y[i + 1], T[i + 1]
    chord = np.linalg.norm(y1 - y0)

    def corrected(sigma):
        # the cubic through both points, at the arclength where its hyperplane cuts the chord
        guess = _hermite(y0, t0, y1, t1, chord * sigma / (t0 @ (y1 - y0)))
        guess = guess + (sigma - t0 @ (guess - y0)) * t0
        found = scaled.correct(guess, t0, t0 @ y0 + sigma, 4 * s.max_iter)
        if found is None:
            raise NotConverged("turning point refinement lost the curve")
        return found

    def omega_slope(sigma):
        found = corrected(sigma)
        return scaled.tangent(found[0], t0, found[2])[-1]

    sigma1 = t0 @ (y1 - y0)
    try:
        sigma = brentq(omega_slope, 0.0, sigma1, xtol=1e-13, rtol=1e-12)
        y = corrected(sigma)[0]
    except (NotConverged, ValueError):
        return None
    z, omega = scaled.point(y)
    return i, z, omega

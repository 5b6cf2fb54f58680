"""The stepped-sine experiment in the time domain: the reference for harmonic balance.

At each frequency of a list the system ``M x'' + C x' + K x + f_nl(x, x') = F cos(omega t)``
is integrated (scipy ``solve_ivp``, DOP853; or, for one DOF, the classical RK4 on Python
floats at a fixed number of steps per period) from the last steady state until the state at
the start of a forcing period stops changing: with ``d_k`` the change over period ``k`` and
``rho`` the spectral radius of the period map's Jacobian fitted to the last changes (the
transient's decay per period), the remaining distance to the steady state is about
``d_k / (1 - rho)``, and the step is converged when that is below ``tolerance`` times the
state's size. Near a turning point the decay slows down (a Floquet multiplier tends to 1),
which this estimate sees. The transient's end is extrapolated from the same fit (see
:func:`_settle`), and each extrapolation is kept only when the integration confirms it.

A jump is a relative change of the watched DOF's fundamental amplitude by more than
``jump_threshold`` between two steps; it is bracketed by bisection (``refine`` halvings),
each trial starting from the last steady state still on the branch and counted as jumped
when its amplitude is nearer the far side's, and the jump is kept only when the
change across the final bracket still exceeds the threshold (a steep but continuous rise
shrinks under bisection, a jump does not).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike
from scipy.integrate import solve_ivp

from ..results.nonlinear_sweep import Jump, SteppedSine
from ..system import LinearSystem, real_array, require_system
from .aft import FourierBasis
from .harmonic_balance import harmonic_amplitudes

#: Bounds checked before any work: steps per pass and periods per step.
MAX_STEPS = 10_000
MAX_PERIODS = 100_000
#: Bound on the whole experiment: steps x (1 + refine per possible jump) x max_periods.
MAX_TOTAL_PERIODS = 10_000_000
#: Phases sampled on the steady period (for its Fourier coefficients and peak).
PERIOD_SAMPLES = 256
#: Bound on the fixed steps per period of the 1-DOF float engine.
MAX_STEPS_PER_PERIOD = 4096


class _Adaptive:
    """Periods of ``M x'' + C x' + K x + f_nl = F cos(omega t)`` by scipy's DOP853 at
    ``rtol``, ``y = [x, v]``, ``t = 0`` at the start of every period."""

    samples = PERIOD_SAMPLES

    def __init__(self, system: LinearSystem, force: Any, amplitude: np.ndarray, rtol: float):
        self.M_inv = np.linalg.inv(system.M)
        self.C, self.K, self.force, self.F = system.C, system.K, force, amplitude
        self.n, self.rtol = system.n_dof, rtol
        # a displacement scale for the absolute tolerance: the static deflection
        stiffness = np.linalg.norm(system.K, 2) or np.linalg.norm(system.M, 2)
        self.scale = float(np.linalg.norm(amplitude)) / stiffness or 1.0

    def rhs(self, omega):
        n, M_inv, C, K, F, force = self.n, self.M_inv, self.C, self.K, self.F, self.force

        def f(t, y):
            x, v = y[:n], y[n:]
            a = M_inv @ (F * np.cos(omega * t) - C @ v - K @ x - force.force(x, v))
            return np.concatenate((v, a))

        return f

    def _solve(self, y0, omega, t_eval):
        sol = solve_ivp(
            self.rhs(omega),
            (0.0, t_eval[-1]),
            y0,
            method="DOP853",
            t_eval=t_eval,
            rtol=self.rtol,
            atol=self.rtol * 1e-3 * max(np.abs(y0).max(), self.scale),
        )
        if sol.status != 0 or not np.all(np.isfinite(sol.y)):
            raise ArithmeticError(
                f"stepped sine: the time integration failed at omega = {omega:.6g} rad/s"
            )
        return sol.y

    def periods(self, y0, omega, count: int) -> np.ndarray:
        """The states at the ends of ``count`` periods from ``y0``, shape (count, 2n)."""
        return self._solve(y0, omega, (2 * np.pi / omega) * np.arange(1, count + 1)).T

    def period(self, y0, omega) -> tuple[np.ndarray, np.ndarray]:
        """``x`` on :attr:`samples` phases of one period from ``y0``, shape (N, n), and
        the end state (2n,)."""
        N = self.samples
        y = self._solve(y0, omega, (2 * np.pi / omega) * np.arange(1, N + 1) / N)
        x = np.concatenate((np.asarray(y0, dtype=float)[None, : self.n], y[: self.n, :-1].T))
        return x, y[:, -1]


class _FloatRK4:
    """Periods of a 1-DOF system by the classical RK4 on Python floats, ``samples`` fixed
    steps per period (the phases of the force repeat every period: its values at the
    half steps are computed once). A 1-DOF state is two numbers, on which numpy's
    per-call cost dominates; here a period of 64 steps takes some 0.2 ms."""

    def __init__(self, system: LinearSystem, force: Any, amplitude: np.ndarray, steps: int):
        from .scalar import element_function

        self.m, self.c, self.k = (float(a[0, 0]) for a in (system.M, system.C, system.K))
        parts = [element_function(e) for e in force.elements] or [lambda d, s: 0.0]
        self.g = parts[0] if len(parts) == 1 else (lambda d, s: sum(p(d, s) for p in parts))
        self.samples = steps
        F = float(amplitude[0])
        self.load = [F * math.cos(math.pi * j / steps) for j in range(2 * steps + 1)]

    def _run(self, x: float, v: float, omega: float, xs: list | None):
        """One period from ``(x, v)``; the displacements at the step starts go to ``xs``."""
        N, g, c, k, load = self.samples, self.g, self.c, self.k, self.load
        h = 2 * math.pi / (omega * N)
        h2, h6, im = 0.5 * h, h / 6, 1.0 / self.m
        for i in range(N):
            if xs is not None:
                xs.append(x)
            f0, f1, f2 = load[2 * i], load[2 * i + 1], load[2 * i + 2]
            a1 = (f0 - c * v - k * x - g(x, v)) * im
            x2, v2 = x + h2 * v, v + h2 * a1
            a2 = (f1 - c * v2 - k * x2 - g(x2, v2)) * im
            x3, v3 = x + h2 * v2, v + h2 * a2
            a3 = (f1 - c * v3 - k * x3 - g(x3, v3)) * im
            x4, v4 = x + h * v3, v + h * a3
            a4 = (f2 - c * v4 - k * x4 - g(x4, v4)) * im
            x += h6 * (v + 2 * (v2 + v3) + v4)
            v += h6 * (a1 + 2 * (a2 + a3) + a4)
        if not (math.isfinite(x) and math.isfinite(v)):
            raise ArithmeticError(
                f"stepped sine: the time integration failed at omega = {omega:.6g} rad/s"
            )
        return x, v

    def periods(self, y0, omega, count: int) -> np.ndarray:
        x, v = float(y0[0]), float(y0[1])
        out = np.empty((count, 2))
        try:
            for i in range(count):
                x, v = self._run(x, v, omega, None)
                out[i] = x, v
        except OverflowError:  # a float power overflowed: the state is no longer finite
            raise ArithmeticError(
                f"stepped sine: the time integration failed at omega = {omega:.6g} rad/s"
            ) from None
        return out

    def period(self, y0, omega) -> tuple[np.ndarray, np.ndarray]:
        xs: list[float] = []
        x, v = self._run(float(y0[0]), float(y0[1]), omega, xs)
        return np.array(xs)[:, None], np.array([x, v])


def _settle(engine, y0, omega, tolerance, max_periods):
    """``(y, periods, converged)``: the state at the start of a steady period.

    Periods are integrated in cycles of ``m + 1`` (``m = 2n``, the state's size). The
    cycle's differences ``d_i`` fit the period map's Jacobian ``J`` (``d_{i+1} = J d_i``),
    whose spectral radius ``rho`` is the transient's decay per period (when a cycle's
    changes fit no decaying map, at the integrator's noise, the last decay fitted holds);
    the step is steady when ``|d| / (1 - rho) <= tolerance |y|``. Otherwise, while ``rho < 1``, the
    transient's end is extrapolated, ``y + (I - J)^-1 J d`` (vector Steffensen), and kept
    only when the next cycle's first change is smaller than the last one (an
    extrapolation that overshoots off the branch is undone and the step then iterates
    plainly): the steady state the experiment would reach, found in tens of periods
    rather than the hundreds a lightly damped transient takes.
    """
    y = np.array(y0, dtype=float)
    m = y.size
    periods, last, fallback, accelerate, decay = 0, None, None, True, 0.999
    while periods < max_periods:
        count = min(m + 1, max_periods - periods)
        states = engine.periods(y, omega, count)
        periods += count
        d = np.diff(np.vstack((y, states)), axis=0)
        end, change = states[-1], np.linalg.norm(d[-1])
        if last is not None and np.linalg.norm(d[0]) >= last:
            # the extrapolated start is no nearer the steady state: undo it
            y, last, accelerate = fallback, None, False
            continue
        if count < m + 1:
            return end, periods, False
        J = np.linalg.lstsq(d[:-1], d[1:], rcond=1e-12)[0].T
        rho = float(np.abs(np.linalg.eigvals(J)).max())
        if rho < 1:
            decay = rho
        # changes at the integrator's noise fit no map (rho >= 1): the last decay seen holds
        size = np.linalg.norm(end)
        if change / (1 - min(decay, 0.999)) <= tolerance * size:
            return end, periods, True
        y, last = end, None
        if accelerate and rho < 1:
            step = np.linalg.solve(np.eye(m) - J, J @ d[-1])
            if np.all(np.isfinite(step)) and np.linalg.norm(step) <= size:
                y, last, fallback = end + step, change, end
    return y, periods, False


def stepped_sine(
    system: LinearSystem,
    force: Any,
    amplitude: ArrayLike,
    omegas: ArrayLike,
    *,
    initial_state: ArrayLike | None = None,
    dof: int = 0,
    harmonics: int = 7,
    tolerance: float = 1e-6,
    max_periods: int = 2000,
    jump_threshold: float = 0.2,
    refine: int = 6,
    rtol: float = 1e-8,
    steps_per_period: int | None = None,
) -> SteppedSine:
    """One pass of the stepped-sine experiment over ``omegas`` [rad/s], in the given order.

    Parameters
    ----------
    system, force, amplitude
        As for :func:`~springmass.nonlinear.frequency_response.frequency_response`.
    omegas : array_like, shape (k,)
        The steps [rad/s], > 0, monotonic (up or down).
    initial_state : array_like, shape (2n,), optional
        ``[x, v]`` at the first step's start; default rest.
    dof : int
        The DOF column (from 0) whose fundamental amplitude is watched for jumps.
    harmonics : int
        Harmonics kept from each steady period's Fourier series.
    tolerance : float
        Relative distance to the steady state accepted (see the module docstring).
    max_periods : int
        Forcing periods per step at most (a step that needs more is flagged unconverged).
    jump_threshold : float
        Relative change of the fundamental amplitude that counts as a jump.
    refine : int
        Bisections of each jump's frequency bracket (0: none).
    rtol : float
        DOP853's relative tolerance.
    steps_per_period : int, optional
        Of one DOF: integrate by the classical RK4 on floats with this many fixed steps per
        forcing period (its error, about ``(2 pi / N)^4 / 30`` of the amplitude
        per period of the highest harmonic resolved, replaces ``rtol``'s); by
        default DOP853 at ``rtol``, for any number of DOF.
    """
    require_system(system)
    n = system.n_dof
    F = np.atleast_1d(real_array("amplitude", amplitude))
    if F.shape != (n,):
        raise ValueError(f"`amplitude` must have shape ({n},); got {F.shape}")
    w = np.atleast_1d(real_array("omegas", omegas))
    if w.ndim != 1 or not 1 <= len(w) <= MAX_STEPS:
        raise ValueError(f"`omegas` must be a vector of 1..{MAX_STEPS} frequencies")
    if not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise ValueError("`omegas` must be finite and > 0")
    steps = np.diff(w)
    if len(w) > 1 and not (np.all(steps > 0) or np.all(steps < 0)):
        raise ValueError("`omegas` must be strictly increasing or strictly decreasing")
    if not isinstance(max_periods, (int, np.integer)) or not 3 <= max_periods <= MAX_PERIODS:
        raise ValueError(f"`max_periods` must be a whole number in 3..{MAX_PERIODS}")
    if not isinstance(dof, (int, np.integer)) or not 0 <= dof < n:
        raise ValueError(f"`dof` must be a DOF column in 0..{n - 1}; got {dof!r}")
    if not 0 < jump_threshold < 1 or not 0 < tolerance < 1:
        raise ValueError("`jump_threshold` and `tolerance` must be in (0, 1)")
    if not 1e-13 <= rtol <= 1e-3:
        raise ValueError(f"`rtol` must be in [1e-13, 1e-3]; got {rtol:g}")
    if not isinstance(refine, (int, np.integer)) or not 0 <= refine <= 40:
        raise ValueError(f"`refine` must be a whole number in 0..40; got {refine!r}")
    # each step may be followed by a bracketed jump: the worst case the period budget allows
    worst = len(w) * (1 + refine) * max_periods
    if worst > MAX_TOTAL_PERIODS:
        raise ValueError(
            f"{len(w)} steps x (1 + `refine` {refine}) x `max_periods` {max_periods} = {worst} "
            f"periods at most; the limit is {MAX_TOTAL_PERIODS}: fewer steps or periods"
        )
    y = np.zeros(2 * n) if initial_state is None else np.array(initial_state, dtype=float)
    if y.shape != (2 * n,):
        raise ValueError(f"`initial_state` must have shape ({2 * n},); got {y.shape}")
    if steps_per_period is None:
        engine = _Adaptive(system, force, F, rtol)
    else:
        if n != 1:
            raise ValueError(
                f"`steps_per_period` is of a 1-DOF system (the float RK4); this one has {n} DOF"
            )
        if not isinstance(steps_per_period, (int, np.integer)) or not (
            2 * harmonics + 1 <= steps_per_period <= MAX_STEPS_PER_PERIOD
        ):
            raise ValueError(
                f"`steps_per_period` must be a whole number in {2 * harmonics + 1}.."
                f"{MAX_STEPS_PER_PERIOD} (>= 2 harmonics + 1); got {steps_per_period!r}"
            )
        engine = _FloatRK4(system, force, F, int(steps_per_period))
    basis = FourierBasis(harmonics, engine.samples)

    def step(y0, omega):
        """``(Z, peak, y_end, periods, converged, omega)`` of one step from ``y0``."""
        y_start, periods, converged = _settle(engine, y0, omega, tolerance, max_periods)
        x, y_end = engine.period(y_start, omega)
        return basis.project(x), np.abs(x).max(axis=0), y_end, periods + 1, converged, omega

    rows, jumps = [], []
    for omega in w:
        row = step(y, omega)
        if rows and _jumped(rows[-1][0], row[0], dof, jump_threshold):
            jump = _bracket(step, rows[-1], row, dof, jump_threshold, refine)
            if jump is not None:
                jumps.append(jump)
        rows.append(row)
        y = row[2]
    coefficients = np.array([r[0] for r in rows])
    return SteppedSine(
        omega=w,
        coefficients=coefficients,
        amplitude=harmonic_amplitudes(coefficients),
        peak=np.array([r[1] for r in rows]),
        periods=np.array([r[3] for r in rows]),
        converged=np.array([r[4] for r in rows]),
        jumps=tuple(jumps),
        final_state=y,
    )


def _fundamental(Z: np.ndarray, dof: int) -> float:
    return float(np.hypot(Z[1, dof], Z[2, dof]))


def _jumped(Z0, Z1, dof, threshold) -> bool:
    a0, a1 = _fundamental(Z0, dof), _fundamental(Z1, dof)
    return abs(a1 - a0) > threshold * max(a0, a1)


def _bracket(step, before, after, dof, threshold, refine) -> Jump | None:
    """Bisect the frequency between the last step on the branch and the one after the jump:
    a trial whose amplitude is nearer the far side's has jumped. ``None`` when the change
    across the final bracket is below ``threshold`` (a steep but continuous rise)."""
    lo, hi = before, after
    for _ in range(refine):
        trial = step(lo[2], 0.5 * (lo[-1] + hi[-1]))
        a = _fundamental(trial[0], dof)
        if abs(a - _fundamental(hi[0], dof)) < abs(a - _fundamental(lo[0], dof)):
            hi = trial
        else:
            lo = trial
    if not _jumped(lo[0], hi[0], dof, threshold):
        return None
    return Jump(lo[-1], hi[-1], _fundamental(lo[0], dof), _fundamental(hi[0], dof))


def hysteresis(
    system: LinearSystem,
    force: Any,
    amplitude: ArrayLike,
    omegas: ArrayLike,
    **options,
) -> tuple[SteppedSine, SteppedSine]:
    """The experiment up ``omegas`` (increasing) from rest, then down from where it ended.

    ``options`` are those of :func:`stepped_sine`. Returns ``(up, down)``.
    """
    w = np.sort(np.atleast_1d(real_array("omegas", omegas)))
    up = stepped_sine(system, force, amplitude, w, **options)
    options = {**options, "initial_state": up.final_state}
    down = stepped_sine(system, force, amplitude, w[::-1], **options)
    return up, down

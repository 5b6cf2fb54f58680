"""The stepped-sine experiment in the time domain: the reference for harmonic balance.

At each frequency of a list the system ``M x'' + C x' + K x + f_nl(x, x') = F cos(omega t)``
is integrated (scipy ``solve_ivp``, DOP853) from the last steady state until the state at the
start of a forcing period stops changing: with ``d_k`` the change over period ``k`` and
``rho`` the largest ratio ``d_k / d_{k-1}`` over the last few periods (the transient's decay
per period), the remaining distance to the steady state is about ``d_k / (1 - rho)``, and the
step is converged when that is below ``tolerance`` times the state's size. Near a turning
point the decay slows down (a Floquet multiplier tends to 1), which this estimate sees.

A jump is a relative change of the watched DOF's fundamental amplitude by more than
``jump_threshold`` between two steps; it is bracketed by bisection (``refine`` halvings),
each trial starting from the last steady state still on the branch and counted as jumped
when its amplitude is nearer the far side's, and the jump is kept only when the
change across the final bracket still exceeds the threshold (a steep but continuous rise
shrinks under bisection, a jump does not).
"""

from __future__ import annotations

import itertools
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


class _Oscillator:
    """The first-order right-hand side ``y = [x, v]`` at one forcing frequency."""

    def __init__(self, system: LinearSystem, force: Any, amplitude: np.ndarray):
        self.M_inv = np.linalg.inv(system.M)
        self.C, self.K, self.force, self.F = system.C, system.K, force, amplitude
        self.n = system.n_dof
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

    def settle(self, y0, omega, tolerance, max_periods, rtol):
        """``(y, periods, converged)``: the state at the start of a steady period."""
        T = 2 * np.pi / omega
        f = self.rhs(omega)
        y, periods, deltas, chunk = np.array(y0, dtype=float), 0, [], 4
        while periods < max_periods:
            chunk = min(chunk, max_periods - periods)
            sol = solve_ivp(
                f,
                (0.0, chunk * T),
                y,
                method="DOP853",
                t_eval=T * np.arange(1, chunk + 1),
                rtol=rtol,
                atol=rtol * 1e-3 * max(np.abs(y).max(), self.scale),
            )
            if sol.status != 0 or not np.all(np.isfinite(sol.y)):
                raise ArithmeticError(
                    f"stepped sine: the time integration failed at omega = {omega:.6g} rad/s"
                )
            for y_next in sol.y.T:
                periods += 1
                deltas.append(np.linalg.norm(y_next - y))
                y = y_next
                recent = deltas[-6:]
                if len(recent) >= 3:
                    ratios = [b / a for a, b in itertools.pairwise(recent) if a > 0]
                    rho = min(max(ratios, default=0.0), 0.999)
                    if deltas[-1] / (1 - rho) <= tolerance * np.linalg.norm(y):
                        return y, periods, True
            chunk = min(2 * chunk, 64)
        return y, periods, False

    def period(self, y0, omega, rtol, basis: FourierBasis):
        """Coefficients ``(2H + 1, n)``, peak ``(n,)`` and end state of one period from ``y0``."""
        T = 2 * np.pi / omega
        N = basis.samples
        t = T * np.arange(N + 1) / N
        sol = solve_ivp(
            self.rhs(omega),
            (0.0, T),
            y0,
            method="DOP853",
            t_eval=t,
            rtol=rtol,
            atol=rtol * 1e-3 * max(np.abs(y0).max(), self.scale),
        )
        x = sol.y[: self.n, :N].T
        return basis.project(x), np.abs(x).max(axis=0), sol.y[:, -1]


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
    oscillator = _Oscillator(system, force, F)
    basis = FourierBasis(harmonics, PERIOD_SAMPLES)

    def step(y0, omega):
        """``(Z, peak, y_end, periods, converged, omega)`` of one step from ``y0``."""
        y_start, periods, converged = oscillator.settle(y0, omega, tolerance, max_periods, rtol)
        Z, peak, y_end = oscillator.period(y_start, omega, rtol, basis)
        return Z, peak, y_end, periods + 1, converged, omega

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

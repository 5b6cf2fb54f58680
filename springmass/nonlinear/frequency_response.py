"""The nonlinear frequency response: continuation, stability and turning points together."""

from __future__ import annotations

from functools import partial
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..results.nonlinear_sweep import NonlinearSweep, TurningPoint
from ..system import LinearSystem
from .continuation import Settings, follow
from .harmonic_balance import HarmonicBalance, harmonic_amplitudes, peak_amplitudes
from .stability import floquet_exponents, is_stable


def frequency_response(
    system: LinearSystem,
    force: Any,
    amplitude: ArrayLike,
    omega_start: float,
    omega_end: float,
    *,
    harmonics: int = 7,
    samples: int | None = None,
    settings: Settings | None = None,
) -> NonlinearSweep:
    """Periodic steady states of ``M x'' + C x' + K x + f_nl(x, x') = F cos(omega t)`` from
    ``omega_start`` to ``omega_end`` [rad/s], through turning points, with their stability.

    Parameters
    ----------
    system : LinearSystem
        ``M, C, K``.
    force : object
        ``f_nl`` with ``force(x, v)`` and ``jacobian(x, v)`` (the ``NonlinearForce`` protocol).
    amplitude : array_like, shape (n,)
        ``F`` [N].
    omega_start, omega_end : float
        The range [rad/s], > 0; the continuation runs from the first to the second.
    harmonics : int
        ``H``, default 7.
    samples : int, optional
        AFT samples per period (see :mod:`springmass.nonlinear.aft`).
    settings : Settings
        Step control and the bound on points (:class:`continuation.Settings`; default
        ``Settings()``).

    Returns
    -------
    NonlinearSweep
    """
    problem = HarmonicBalance(system, force, amplitude, harmonics, samples)
    path = follow(problem, omega_start, omega_end, settings, partial(floquet_exponents, problem))
    exponents = np.array(path.observed)
    stable = np.array([is_stable(e, w) for e, w in zip(exponents, path.omega)])
    coefficients = np.array([problem.shape(z) for z in path.z])
    turning = []
    for i, z, omega in path.folds:
        Z = problem.shape(z)
        turning.append(
            TurningPoint(
                omega=omega,
                index=i,
                coefficients=Z,
                amplitude=harmonic_amplitudes(Z),
                peak=peak_amplitudes(Z),
                sweep=_sweep_direction(stable, path.tangent[:, -1], i),
            )
        )
    return NonlinearSweep(
        omega=path.omega,
        coefficients=coefficients,
        amplitude=harmonic_amplitudes(coefficients),
        peak=peak_amplitudes(coefficients),
        exponents=exponents,
        stable=stable,
        turning_points=tuple(turning),
        force=problem.amplitude,
        harmonics=problem.harmonics,
        samples=problem.samples,
        complete=path.complete,
        reason=path.reason,
    )


def _sweep_direction(stable: np.ndarray, slope: np.ndarray, i: int) -> int:
    """+1 / -1 when a sweep up / down in frequency along the stable side of the fold between
    points ``i`` and ``i + 1`` arrives at it; 0 when neither side is stable.

    ``slope`` is ``d omega / ds`` along the curve: on the side before the fold the sweep
    travels with the curve, on the side after it against the curve.
    """
    if stable[i]:
        return int(np.sign(slope[i]))
    if stable[i + 1]:
        return int(-np.sign(slope[i + 1]))
    return 0

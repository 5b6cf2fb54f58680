"""The FFT of a simulated run: amplitude spectra of its response and its load, and, for an
impact test, the frequency response estimated from them beside the analytic receptance.

The spectra are those of :func:`springmass.fft.amplitude_spectrum` (no window) of the
numerical displacement ``x_j(t)`` of the run's FIRST initial state on its output grid, and
of the load ``f_j(t)`` there, for each DOF ``j`` the load acts on. An ideal impulse
``I delta(t - a)`` is sampled as ``I / dt`` (split linearly between the two samples around
``a``), so that ``dt sum f_j e^(-i omega t_j)`` is its transform ``I e^(-i omega a)``.

When the load is ONE broadband load (:data:`BROADBAND`) on ONE DOF ``k`` and the run starts
at rest, ``H_jk(omega) = X_j / F_k`` is estimated with
:func:`springmass.fft.frequency_response_estimate` and set beside the receptance
``(K - omega^2 M + i omega C)^-1 e_k`` of :func:`springmass.frequency.frequency_response`:
the impact hammer test, a time <-> frequency cross-check. The estimate is only as good as
the run: it must have decayed by its end (nothing is windowed) and resolve the load.

Pure core: numpy (scipy for the receptance, imported only then).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .fft import amplitude_spectrum, frequency_response_estimate
from .loads import Chirp, Impulse, LoadSum, Pulse, Table
from .results import TimeSeries
from .system import HarmonicForce

#: The loads whose spectrum is spread over a band: one of them alone gives an FRF estimate.
BROADBAND = (Impulse, Pulse, Chirp, Table)


@dataclass(frozen=True, eq=False)
class FrfEstimate:
    """``H_jk = X_j / F_k`` of a run with one broadband load on DOF ``k``.

    Attributes
    ----------
    dof : int
        The loaded DOF ``k`` (0-based).
    keep : ndarray of bool, shape (m,)
        The bins of the run's spectrum where ``|F_k|`` is large enough to divide by.
    H : ndarray, complex, shape (q, n)
        The estimate at the ``q`` kept bins [m/N], one column per responding DOF ``j``.
    H_exact : ndarray, complex, shape (m, n)
        The analytic receptance column ``H_jk`` at every bin [m/N] (``inf`` at a pole).
    """

    dof: int
    keep: np.ndarray
    H: np.ndarray
    H_exact: np.ndarray

    def relative_deviation(self) -> np.ndarray:
        """``|H - H_exact| / |H_exact|`` at the kept bins, shape (q, n) [-] (``nan`` where
        the receptance is 0 or infinite)."""
        exact = self.H_exact[self.keep]
        size = np.abs(exact)
        with np.errstate(divide="ignore", invalid="ignore"):
            out = np.abs(self.H - exact) / size
        return np.where(np.isfinite(size) & (size > 0), out, np.nan)


@dataclass(frozen=True, eq=False)
class RunSpectra:
    """One-sided amplitude spectra of a run (initial state 1), ``m = k // 2 + 1`` bins.

    Attributes
    ----------
    omega : ndarray, shape (m,)
        Bin frequencies ``2 pi i / (k dt)`` [rad/s], from 0 to the Nyquist frequency.
    response : ndarray, shape (m, n)
        Amplitude of each DOF's displacement [m] per bin.
    loaded : tuple of int
        The DOFs (0-based) the load acts on (empty for free vibration).
    load : ndarray, shape (m, len(loaded))
        Amplitude of the force on each loaded DOF [N] per bin.
    frf : FrfEstimate or None
        The frequency-response estimate, when the run is an impact test.
    broadband : bool
        Whether the load is one :data:`BROADBAND` load (on any number of DOFs).
    n_initial : int
        How many initial states the run had (the spectra are of the first).
    """

    omega: np.ndarray
    response: np.ndarray
    loaded: tuple[int, ...]
    load: np.ndarray
    frf: FrfEstimate | None
    broadband: bool
    n_initial: int

    @property
    def frequency(self) -> np.ndarray:
        """``omega / (2 pi)`` [Hz], shape (m,)."""
        return self.omega / (2.0 * np.pi)


def load_samples(force, t: np.ndarray, n: int) -> np.ndarray:
    """The load on the uniform grid ``t`` (k,) [s], shape (k, n) [N]; zeros for ``None``.

    ``force`` is a :class:`~springmass.system.HarmonicForce` or a load of
    :mod:`springmass.loads`, evaluated as ``force(t)``; its ideal impulses are added as
    ``I / dt`` at the samples around their times (see the module notes).
    """
    t = np.asarray(t, dtype=float)
    if force is None:
        return np.zeros((t.size, n))
    samples = np.array(force(t), dtype=float).reshape(t.size, n)
    impulses = () if isinstance(force, HarmonicForce) else force.impulses()
    dt = (t[-1] - t[0]) / (t.size - 1)
    for at, magnitude in impulses:
        position = (at - t[0]) / dt
        if not -1e-9 <= position <= t.size - 1 + 1e-9:
            continue  # outside the run
        j = min(int(np.floor(position + 1e-9)), t.size - 1)
        share = min(max(position - j, 0.0), 1.0) if j < t.size - 1 else 0.0
        samples[j] += (1.0 - share) * np.asarray(magnitude) / dt
        if share > 0.0:
            samples[j + 1] += share * np.asarray(magnitude) / dt
    return samples


def broadband_load(force):
    """The one :data:`BROADBAND` load ``force`` is (a sum of that one load only counts),
    or ``None``."""
    if isinstance(force, LoadSum) and len(force.loads) == 1:
        force = force.loads[0]
    return force if isinstance(force, BROADBAND) else None


def run_spectra(ts: TimeSeries, at_rest: bool = True) -> RunSpectra | None:
    """The spectra of ``ts``'s first initial state, or ``None`` when its displacement is not
    finite (an adaptive solver gave up: :attr:`TimeSeries.warnings` says so).

    Parameters
    ----------
    ts : TimeSeries
        A run on a uniform grid of ``k >= 2`` times.
    at_rest : bool
        Whether the first initial state is at rest (``x0 = v0 = 0``); an FRF is estimated
        only then, since a free response would be read as the load's.
    """
    x = ts.x[0]
    if not np.all(np.isfinite(x)):
        return None
    n = ts.n_dof
    samples = load_samples(ts.force, ts.t, n)
    loaded = tuple(int(j) for j in np.flatnonzero(np.any(samples != 0.0, axis=0)))
    response = amplitude_spectrum(ts.t, x)
    load = amplitude_spectrum(ts.t, samples[:, list(loaded)]).amplitude
    broadband = broadband_load(ts.force) is not None
    frf = None
    if at_rest and len(loaded) == 1 and broadband:
        frf = _frf(ts, samples[:, loaded[0]], loaded[0], response.omega)
    return RunSpectra(
        response.omega, response.amplitude, loaded, load, frf, broadband, ts.n_initial
    )


def _frf(ts: TimeSeries, f: np.ndarray, k: int, omega: np.ndarray) -> FrfEstimate:
    from .frequency import frequency_response

    estimate = frequency_response_estimate(ts.t, ts.x[0], f)
    keep = np.isin(omega, estimate.omega)
    unit = np.zeros(ts.n_dof)
    unit[k] = 1.0
    return FrfEstimate(k, keep, estimate.H, frequency_response(ts.system, unit, omega))


__all__ = [
    "BROADBAND",
    "FrfEstimate",
    "RunSpectra",
    "broadband_load",
    "load_samples",
    "run_spectra",
]

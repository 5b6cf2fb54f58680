"""One-sided amplitude spectra of uniformly sampled runs, and frequency-response estimates.

Normalisation. For ``n`` samples ``x_j = x(t_0 + j dt)`` and ``X_k = sum_j x_j
e^(-2 pi i j k / n)`` (numpy's ``rfft``), the amplitude at ``omega_k = 2 pi k / (n dt)``
is ``|X_k| / n`` at ``k = 0`` and, for even ``n``, at the Nyquist bin ``k = n / 2``, and
``2 |X_k| / n`` at every other bin: a cosine ``A cos(omega_k t + phase)`` on a bin reads
``A`` there and 0 elsewhere, a constant ``c`` reads ``|c|`` at 0, and
``mean(x^2) = amp_0^2 + sum amp_k^2 / 2 (+ amp_(n/2)^2)`` (Parseval). Off a bin a
cosine leaks into its neighbours and its peak reads low, by up to 36 % halfway between two.

A window multiplies the samples by ``w_j`` and divides the amplitudes by ``mean(w)`` (the
coherent gain), so an on-bin cosine still reads ``A`` at its bin. ``"hann"``
(``w_j = sin^2(pi j / n)``) spreads it over the two neighbours too (``A / 2`` each), reads
at most 15 % low off a bin, and its leakage falls as the cube of the distance in bins
instead of linearly; it no longer satisfies Parseval (its noise gain is 1.5).

Pure core: numpy only.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

#: Samples are uniform when every step is within this fraction of the mean step: a grid
#: ``t0 + j dt`` rounded to floats is, a record with a dropped or doubled sample is not.
UNIFORM_RTOL = 1e-6
MAX_SAMPLES = 10_000_000
WINDOWS = ("none", "hann")
#: Bins where the load's |F| is below this fraction of its peak are left out of an estimate
#: of H = X / F: there the quotient divides by rounding and leakage (-60 dB).
LOAD_THRESHOLD = 1e-3


class AmplitudeSpectrum(NamedTuple):
    """``omega`` [rad/s], shape (m,), ``m = n // 2 + 1``; ``amplitude`` in the units of
    ``x``, shape (m, ...) (the trailing axes of ``x``)."""

    omega: np.ndarray
    amplitude: np.ndarray

    @property
    def frequency(self) -> np.ndarray:
        """``omega / (2 pi)`` [Hz], shape (m,)."""
        return self.omega / (2.0 * np.pi)


class FrequencyResponseEstimate(NamedTuple):
    """``omega`` [rad/s], shape (q,), the bins kept; ``H = X / F`` there, complex, shape
    (q, ...) (the trailing axes of the response), in response units per load unit
    (m/N: a receptance, for a displacement response to a force)."""

    omega: np.ndarray
    H: np.ndarray


def amplitude_spectrum(t: ArrayLike, x: ArrayLike, window: str = "none") -> AmplitudeSpectrum:
    """One-sided amplitude spectrum of uniformly sampled signals.

    Parameters
    ----------
    t : array_like, shape (n,)
        Uniform sample times [s], n >= 2.
    x : array_like, shape (n, ...)
        Signals sampled at ``t``, time on the first axis (e.g. (n, n_dof)).
    window : {"none", "hann"}
        Taper applied before the transform, amplitude-corrected (see the module notes).

    Returns
    -------
    AmplitudeSpectrum
        ``omega`` [rad/s] of shape (n // 2 + 1,) and ``amplitude`` of shape
        (n // 2 + 1, ...), normalised so that an on-bin cosine of amplitude A reads A.
    """
    t, x = _samples(t, x, "x")
    if window not in WINDOWS:
        raise ValueError(f"`window` must be one of {', '.join(WINDOWS)}; got {window!r}")
    n = t.size
    if window == "hann":
        w = np.sin(np.pi * np.arange(n) / n) ** 2
        x = x * w.reshape((n,) + (1,) * (x.ndim - 1))
        gain = w.mean()
    else:
        gain = 1.0
    amplitude = np.abs(np.fft.rfft(x, axis=0)) / (n * gain)
    # every bin but 0 (and n/2 for even n) stands for two conjugate ones of the full DFT
    amplitude[1 : (n + 1) // 2] *= 2.0
    return AmplitudeSpectrum(_omega(t), amplitude)


def frequency_response_estimate(
    t: ArrayLike, response: ArrayLike, load: ArrayLike, threshold: float = LOAD_THRESHOLD
) -> FrequencyResponseEstimate:
    """``H(omega) = X(omega) / F(omega)`` of a run driven by one broadband load.

    ``X_k / F_k`` is the receptance ``H(omega_k)`` of a linear system when the run starts
    at rest, has decayed by its end (no window is applied, so none is needed) and is
    sampled finely enough for its sums to be the Fourier integrals; the error of the
    sums is ``O(dt^2)`` where the load or the response has a kink (e.g. ``dt^2 / (12 m)``
    absolute, for a 1-DOF struck by an ideal impulse).

    Parameters
    ----------
    t : array_like, shape (n,)
        Uniform sample times [s].
    response : array_like, shape (n, ...)
        Response samples (e.g. displacement [m], shape (n, n_dof)).
    load : array_like, shape (n,)
        The load's samples (e.g. force [N]).
    threshold : float
        Bins where ``|F|`` is below ``threshold * max |F|`` are left out; in (0, 1).

    Returns
    -------
    FrequencyResponseEstimate
        ``omega`` [rad/s] of the kept bins and ``H`` there, shape (q, ...).
    """
    t, x = _samples(t, response, "response")
    _, f = _samples(t, load, "load")
    if f.ndim != 1:
        raise ValueError(f"`load` must be one signal of shape ({t.size},); got {f.shape}")
    if not 0.0 < threshold < 1.0:
        raise ValueError(f"`threshold` must be in (0, 1); got {threshold}")
    F = np.fft.rfft(f)
    peak = np.abs(F).max()
    if peak == 0.0:
        raise ValueError("`load` must not be zero at every sample")
    keep = np.abs(F) >= threshold * peak
    X = np.fft.rfft(x, axis=0)[keep]
    H = X / F[keep].reshape((-1,) + (1,) * (x.ndim - 1))
    return FrequencyResponseEstimate(_omega(t)[keep], H)


def _omega(t: np.ndarray) -> np.ndarray:
    n = t.size
    dt = (t[-1] - t[0]) / (n - 1)
    return 2.0 * np.pi * np.fft.rfftfreq(n, dt)


def _samples(t: ArrayLike, x: ArrayLike, name: str) -> tuple[np.ndarray, np.ndarray]:
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if t.ndim != 1 or t.size < 2:
        raise ValueError(f"`t` must be a 1-D array of at least 2 times; got shape {t.shape}")
    if t.size > MAX_SAMPLES:
        raise ValueError(f"`t` must have at most {MAX_SAMPLES:,} samples; got {t.size:,}")
    if x.ndim == 0 or x.shape[0] != t.size:
        raise ValueError(f"`{name}` must have {t.size} samples on its first axis; got {x.shape}")
    if not np.all(np.isfinite(t)):
        raise ValueError("`t` must be finite")
    if not np.all(np.isfinite(x)):
        raise ValueError(f"`{name}` must be finite")
    steps = np.diff(t)
    dt = (t[-1] - t[0]) / (t.size - 1)
    if not dt > 0 or np.abs(steps - dt).max() > UNIFORM_RTOL * dt:
        raise ValueError(
            f"`t` must be uniform and increasing (every step within {UNIFORM_RTOL:g} of "
            "the mean step)"
        )
    return t, x

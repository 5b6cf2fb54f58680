"""Response spectra of a ground-acceleration record, exact for the piecewise-linear record.

Each oscillator ``z'' + 2 zeta omega z' + omega^2 z = -a_g(t)`` (``z`` relative to the ground,
at rest at the record's first sample) is carried from sample to sample by the exact solution
for a ground acceleration linear between samples: the recurrence of N. C. Nigam and
P. C. Jennings, "Calculation of response spectra from strong-motion earthquake records",
Bull. Seism. Soc. Am. 59 (1969) 909-922. It is written here in the oscillator's complex
modal coordinate ``q = z' - conj(mu) z`` with ``mu = -zeta omega + i omega_d``, for which
``q' = mu q - a_g``: one step of all oscillators is then one complex multiply-add,

    q[n+1] = e^(mu h) q[n] - h ((phi1 - phi2) a[n] + phi2 a[n+1]),
    phi1(x) = (e^x - 1) / x,   phi2(x) = (e^x - 1 - x) / x^2,   x = mu h,

and ``z = Im(q) / omega_d``, ``z' = Re(q) - zeta omega z``. The coefficients depend on the
step ``h``; they are computed once per distinct step length (once per oscillator for a
uniform record). The loop runs over the record's samples, every oscillator at once.

Peaks are read at the record's samples, over the record only: no free vibration after
its last sample (as eqsig does, and as most codes do for records that end quiet). What
happens after the record is then the caller's choice: append zero samples to include a
free vibration of a chosen length. A peak between two samples is missed by at most a
factor ``cos(omega h / 2)`` of a locally sinusoidal response, so periods below about
``10 h`` are read low by up to 5 %.

Pure core: numpy only.
"""

from __future__ import annotations

from collections.abc import Iterator
from math import factorial

import numpy as np
from numpy.typing import ArrayLike

from .results.spectrum import OscillatorResponse, ResponseSpectrum

#: Limits of the inputs: enough for any recorded ground motion (a 200 Hz record of
#: 80 minutes) and any spectrum; a call costs about 20 ns per sample and oscillator.
MAX_SAMPLES = 1_000_000
MAX_PERIODS = 10_000
MAX_DAMPING_RATIOS = 100
MAX_WORK = 2_000_000_000  # samples x oscillators: under a minute
#: Values of each history :func:`oscillator_response` returns (160 MB each at the limit).
MAX_HISTORY_VALUES = 20_000_000
#: Complex elements held per chunk of samples (16 MB): bounds the memory of any call.
CHUNK_ELEMENTS = 2**20
#: Longest chunk of samples: the measured optimum for 400 oscillators (cache-resident).
MAX_CHUNK_SAMPLES = 128
#: Below this |x|, ``phi2(x) = sum_k x^k / (k + 2)!`` is summed, as the quotient would lose
#: ``log10(1 / |x|)`` digits; 16 terms leave a truncation below 1e-19 at |x| = 0.5.
SERIES_RADIUS = 0.5
_PHI2_SERIES = np.array([1.0 / factorial(k + 2) for k in range(16)])


def response_spectrum(
    time: ArrayLike, acceleration: ArrayLike, periods: ArrayLike, damping_ratios: ArrayLike
) -> ResponseSpectrum:
    """Peak responses of damped 1-DOF oscillators to a ground-acceleration record.

    Parameters
    ----------
    time : array_like, shape (k,)
        Sample times [s], finite and strictly increasing (not necessarily uniform), k >= 2.
    acceleration : array_like, shape (k,)
        Ground acceleration ``a_g`` at those times [m/s^2], linear between samples.
    periods : array_like, shape (p,)
        Oscillator periods [s], finite and > 0.
    damping_ratios : array_like, shape (d,)
        Damping ratios in [0, 1).

    Returns
    -------
    ResponseSpectrum
        ``sd``, ``sv``, ``sa`` of shape (d, p): the largest absolute values at the record's
        samples, from rest at ``time[0]``, over the record only (see the module notes).

    Raises
    ------
    ValueError
        Naming the parameter: unsorted or non-finite times, a non-finite acceleration,
        periods not finite and positive, damping ratios outside [0, 1), sizes over the limits.
    """
    t, a, T, zeta = _validate(time, acceleration, periods, damping_ratios)
    shape = (zeta.size, T.size)
    sd = np.zeros(zeta.size * T.size)
    sv, sa = np.zeros_like(sd), np.zeros_like(sd)
    for z, v, acc in _histories(t, a, T, zeta):
        # in place: the running peaks take no memory beyond the chunk's
        np.maximum(sd, np.abs(z).max(axis=0), out=sd)
        np.maximum(sv, np.abs(v).max(axis=0), out=sv)
        np.maximum(sa, np.abs(acc).max(axis=0), out=sa)
    return ResponseSpectrum(T, zeta, sd.reshape(shape), sv.reshape(shape), sa.reshape(shape))


def oscillator_response(
    time: ArrayLike, acceleration: ArrayLike, periods: ArrayLike, damping_ratios: ArrayLike
) -> OscillatorResponse:
    """Time histories of the oscillators of :func:`response_spectrum`, at every sample.

    Same parameters and checks as :func:`response_spectrum`; the histories have shape
    (k, d, p) (``k * d * p`` floats each: meant for a few oscillators).
    """
    t, a, T, zeta = _validate(time, acceleration, periods, damping_ratios)
    values = t.size * T.size * zeta.size
    if values > MAX_HISTORY_VALUES:
        raise ValueError(
            f"samples x periods x damping ratios must be at most {MAX_HISTORY_VALUES:,} "
            f"for histories; got {values:,} (response_spectrum takes more)"
        )
    parts = list(zip(*_histories(t, a, T, zeta)))
    z, v, acc = (np.concatenate(p).reshape(t.size, zeta.size, T.size) for p in parts)
    return OscillatorResponse(t, z, v, acc)


def _histories(
    t: np.ndarray, a: np.ndarray, T: np.ndarray, zeta: np.ndarray
) -> Iterator[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """``(z, z', z'' + a_g)`` of every oscillator, chunk by chunk of samples.

    Each yielded array has shape (m, d * p), oscillators flattened damping-ratio-major;
    the chunks together cover the k samples in order, the first one starting at rest.
    """
    omega = np.tile(2.0 * np.pi / T, zeta.size)
    zw = np.repeat(zeta, T.size) * omega
    omega_d = omega * np.sqrt(np.repeat((1.0 - zeta) * (1.0 + zeta), T.size))
    mu = -zw + 1j * omega_d
    two_zw, omega2 = 2.0 * zw, omega**2

    n_osc = omega.size
    rows = max(1, min(MAX_CHUNK_SAMPLES, CHUNK_ELEMENTS // n_osc))
    Q = np.zeros((rows + 1, n_osc), dtype=complex)  # Q[0]: the state before the chunk
    yield (np.zeros((1, n_osc)),) * 3  # at rest at the first sample
    steps = np.diff(t)
    for start in range(0, steps.size, rows):
        m = min(rows, steps.size - start)
        lengths, which = np.unique(steps[start : start + m], return_inverse=True)
        E, c0, c1 = _step_coefficients(lengths, mu)
        G = c0[which] * a[start : start + m, None]
        G += c1[which] * a[start + 1 : start + m + 1, None]
        for j in range(m):  # the recurrence: the one loop, over samples
            np.multiply(Q[j], E[which[j]], out=Q[j + 1])
            Q[j + 1] += G[j]
        z = Q[1 : m + 1].imag / omega_d
        v = Q[1 : m + 1].real - zw * z
        yield z, v, -(two_zw * v + omega2 * z)
        Q[0] = Q[m]


def _step_coefficients(h: np.ndarray, mu: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``e^(mu h)``, ``-h (phi1 - phi2)``, ``-h phi2`` for each step length and oscillator.

    ``h`` has shape (u,), ``mu`` shape (n,); each result has shape (u, n).
    """
    x = h[:, None] * mu
    em1 = np.expm1(x)  # complex expm1: no cancellation at small |x|
    phi1 = em1 / x
    small = np.abs(x) < SERIES_RADIUS
    phi2 = np.empty_like(x)
    big = ~small
    phi2[big] = (em1[big] - x[big]) / x[big] ** 2
    xs = x[small]
    acc = np.full_like(xs, _PHI2_SERIES[-1])
    for c in _PHI2_SERIES[-2::-1]:  # Horner
        acc = acc * xs + c
    phi2[small] = acc
    hh = h[:, None]
    return em1 + 1.0, -hh * (phi1 - phi2), -hh * phi2


def _validate(
    time: ArrayLike, acceleration: ArrayLike, periods: ArrayLike, damping_ratios: ArrayLike
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    t = _vector(time, "time", MAX_SAMPLES)
    a = _vector(acceleration, "acceleration", MAX_SAMPLES)
    T = _vector(periods, "periods", MAX_PERIODS)
    zeta = _vector(damping_ratios, "damping_ratios", MAX_DAMPING_RATIOS)
    if t.size < 2:
        raise ValueError(f"`time` must have at least 2 samples; got {t.size}")
    if a.size != t.size:
        raise ValueError(f"`acceleration` must have one value per time ({t.size}); got {a.size}")
    for name, values in (("time", t), ("acceleration", a)):
        bad = np.flatnonzero(~np.isfinite(values))
        if bad.size:
            raise ValueError(f"`{name}` must be finite; sample {bad[0]} is {values[bad[0]]}")
    back = np.flatnonzero(np.diff(t) <= 0)
    if back.size:
        i = back[0]
        raise ValueError(
            f"`time` must be strictly increasing; sample {i + 1} ({t[i + 1]}) follows {t[i]}"
        )
    if not np.all(np.isfinite(T) & (T > 0)):
        raise ValueError("`periods` must be finite and > 0")
    if not np.all((zeta >= 0) & (zeta < 1)):
        raise ValueError("`damping_ratios` must be in [0, 1)")
    work = t.size * T.size * zeta.size
    if work > MAX_WORK:
        raise ValueError(
            f"samples x periods x damping ratios must be at most {MAX_WORK:,}; got {work:,}"
        )
    return t, a, T, zeta


def _vector(values: ArrayLike, name: str, limit: int) -> np.ndarray:
    out = np.asarray(values, dtype=float)
    if out.ndim != 1 or out.size == 0:
        raise ValueError(f"`{name}` must be a non-empty 1-D array; got shape {out.shape}")
    if out.size > limit:
        raise ValueError(f"`{name}` must have at most {limit:,} values; got {out.size:,}")
    return out

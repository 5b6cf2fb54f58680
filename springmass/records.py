"""A synthetic ground-acceleration record: an enveloped, filtered random process, seeded.

For when no recorded motion may be shipped. The model is the classic one of structural
dynamics textbooks (e.g. A. K. Chopra, *Dynamics of Structures*; R. W. Clough and
J. Penzien, *Dynamics of Structures*, 1975, ch. 25):

1. white noise, ``n`` samples of ``N(0, 1)`` from ``numpy.random.default_rng(seed)``;
2. filtered by the Kanai-Tajimi ground filter (the soil as a damped oscillator, ``omega_g``,
   ``zeta_g``) and the Clough-Penzien high-pass (``omega_f``, ``zeta_f``), which takes out
   the long-period content that would make the ground velocity and displacement drift:

       H(w) = (omega_g^2 + 2 i zeta_g omega_g w) / (omega_g^2 - w^2 + 2 i zeta_g omega_g w)
              * w^2 / (omega_f^2 - w^2 + 2 i zeta_f omega_f w),

   applied to the noise's FFT (the record is padded to twice its length first, so that
   the filter's circular wrap falls outside it);
3. multiplied by the envelope of P. C. Jennings, G. W. Housner and N. C. Tsai (1968):
   ``(t / rise)^2`` up to ``rise``, 1 up to ``strong_end``, then
   ``exp(-decay (t - strong_end))``;
4. scaled to the peak ground acceleration ``pga``.

The same arguments give the same record, bit for bit, with a given numpy: numpy's
``Generator`` streams are stable across versions except for bug fixes. The record is not
baseline-corrected: the envelope brings back a little long-period content, so the ground
velocity ends near, not at, zero (0.1 m/s for the defaults, against a PGV of 0.44 m/s).

Pure core: numpy only.
"""

from __future__ import annotations

import numpy as np

MAX_SAMPLES = 1_000_000


def synthetic_ground_motion(
    samples: int = 4000,
    dt: float = 0.01,
    pga: float = 3.0,
    seed: int = 20240611,
    omega_g: float = 5.0 * np.pi,
    zeta_g: float = 0.6,
    omega_f: float = 0.5 * np.pi,
    zeta_f: float = 0.6,
    rise: float = 2.0,
    strong_end: float = 10.0,
    decay: float = 0.5,
) -> tuple[np.ndarray, np.ndarray]:
    """Times and ground acceleration of a seeded, enveloped, filtered random process.

    Parameters
    ----------
    samples : int
        Number of samples ``n`` (>= 2, at most :data:`MAX_SAMPLES`).
    dt : float
        Sample step [s], > 0.
    pga : float
        Peak ground acceleration, ``max |a|`` [m/s^2], > 0 (3 m/s^2: a strong motion).
    seed : int
        Seed of ``numpy.random.default_rng``.
    omega_g, zeta_g : float
        Kanai-Tajimi ground frequency [rad/s] and damping ratio (defaults: firm soil,
        2.5 Hz and 0.6).
    omega_f, zeta_f : float
        Clough-Penzien high-pass corner [rad/s] and damping ratio (0.25 Hz, 0.6).
    rise, strong_end, decay : float
        Envelope: quadratic rise to ``rise`` [s], strong phase to ``strong_end`` [s], then
        exponential decay at ``decay`` [1/s].

    Returns
    -------
    t : ndarray, shape (n,)
        ``j * dt`` [s].
    a : ndarray, shape (n,)
        Ground acceleration [m/s^2], ``max |a| == pga``.
    """
    if not 2 <= samples <= MAX_SAMPLES:
        raise ValueError(f"`samples` must be in [2, {MAX_SAMPLES:,}]; got {samples}")
    for name, value in (
        ("dt", dt),
        ("pga", pga),
        ("omega_g", omega_g),
        ("zeta_g", zeta_g),
        ("omega_f", omega_f),
        ("zeta_f", zeta_f),
        ("rise", rise),
        ("decay", decay),
    ):
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"`{name}` must be finite and > 0; got {value}")
    if not (np.isfinite(strong_end) and strong_end >= rise):
        raise ValueError(f"`strong_end` must be finite and >= `rise`; got {strong_end}")

    noise = np.random.default_rng(seed).standard_normal(samples)
    padded = 2 * samples
    w = 2.0 * np.pi * np.fft.rfftfreq(padded, dt)
    ground = (omega_g**2 + 2j * zeta_g * omega_g * w) / (
        omega_g**2 - w**2 + 2j * zeta_g * omega_g * w
    )
    high_pass = w**2 / (omega_f**2 - w**2 + 2j * zeta_f * omega_f * w)
    filtered = np.fft.irfft(np.fft.rfft(noise, padded) * ground * high_pass, padded)[:samples]

    t = np.arange(samples) * dt
    envelope = np.where(
        t < rise,
        (t / rise) ** 2,
        np.exp(-decay * np.clip(t - strong_end, 0.0, None)),
    )
    a = filtered * envelope
    return t, a * (pga / np.abs(a).max())

"""Alternating frequency-time (AFT): Fourier coefficients to time samples and back.

A periodic signal of angular frequency ``omega`` truncated to ``H`` harmonics is held as real
coefficients ``Z`` of shape ``(2H + 1, n)`` [unit of the signal], axis order
``[harmonic, dof]``: row 0 is the mean, row ``2k - 1`` the ``cos(k omega t)`` and row ``2k``
the ``sin(k omega t)`` coefficient (``k = 1..H``). Flattened (``Z.ravel()``) the index is
``row * n + dof``, the layout of every harmonic-balance vector and matrix in this package.

The nonlinear force is evaluated on ``N`` equally spaced samples of one period,
``theta_j = 2 pi j / N``, and projected back with ``numpy.fft.fft``. The projection of a
product is exact (no aliasing onto the retained harmonics) when the product holds harmonics
up to ``N - H - 1`` at most: a cubic of an ``H``-harmonic signal holds ``3H``, so ``N >= 4H + 1``
is exact for a cubic spring. The default ``N`` is the power of two ``>= 6H + 1``: that
resolves every harmonic a cubic produces (``3H < N / 2``, so the sampled force itself is
represented without folding, not just its retained part), and a power of two is the FFT's
fastest size. Non-smooth forces (friction, stops, ``v |v|``) have infinitely many harmonics;
they alias for any ``N`` and converge as ``N`` grows.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Bounds on the number of harmonics and time samples, checked before any work.
MAX_HARMONICS = 64
MAX_SAMPLES = 4096


def default_samples(harmonics: int) -> int:
    """The power of two ``>= 6 H + 1`` (see the module docstring)."""
    return 1 << int(np.ceil(np.log2(6 * harmonics + 1)))


@dataclass(frozen=True, eq=False)
class FourierBasis:
    """The basis ``[1, cos k theta, sin k theta]`` on ``N`` samples of one period.

    Parameters
    ----------
    harmonics : int
        ``H`` >= 1, at most :data:`MAX_HARMONICS`.
    samples : int, optional
        ``N`` time samples per period, ``>= 2H + 1`` (so that every retained harmonic is
        resolved); default :func:`default_samples`.

    Attributes
    ----------
    synthesis : ndarray, shape (N, 2H + 1)
        ``Gamma``: time samples ``x_j = Gamma @ Z``.
    derivative : ndarray, shape (2H + 1, 2H + 1)
        ``D``: coefficients of ``d/dtheta``; ``x' = omega * Gamma @ D @ Z``.
    rate : ndarray, shape (N, 2H + 1)
        ``Gamma @ D``: time samples of ``d/dtheta``.
    """

    harmonics: int
    samples: int | None = None

    def __post_init__(self):
        H = self.harmonics
        if not isinstance(H, (int, np.integer)) or not 1 <= H <= MAX_HARMONICS:
            raise ValueError(f"`harmonics` must be a whole number in 1..{MAX_HARMONICS}; got {H!r}")
        N = default_samples(H) if self.samples is None else self.samples
        if not isinstance(N, (int, np.integer)) or not 2 * H + 1 <= N <= MAX_SAMPLES:
            raise ValueError(
                f"`samples` must be a whole number in {2 * H + 1}..{MAX_SAMPLES} "
                f"(>= 2 harmonics + 1); got {N!r}"
            )
        object.__setattr__(self, "harmonics", int(H))
        object.__setattr__(self, "samples", int(N))
        k = np.arange(1, H + 1)
        theta = 2 * np.pi * np.arange(N) / N
        gamma = np.empty((N, 2 * H + 1))
        gamma[:, 0] = 1.0
        gamma[:, 1::2] = np.cos(np.outer(theta, k))
        gamma[:, 2::2] = np.sin(np.outer(theta, k))
        D = np.zeros((2 * H + 1, 2 * H + 1))
        # d/dtheta (a cos k theta + b sin k theta) = k b cos k theta - k a sin k theta
        D[2 * k - 1, 2 * k] = k
        D[2 * k, 2 * k - 1] = -k
        rate = gamma @ D
        for a in (gamma, D, rate):
            a.setflags(write=False)
        object.__setattr__(self, "synthesis", gamma)
        object.__setattr__(self, "derivative", D)
        object.__setattr__(self, "rate", rate)
        object.__setattr__(self, "_gather", _gather(H, N))

    @property
    def size(self) -> int:
        """``2H + 1``, the number of coefficient rows."""
        return 2 * self.harmonics + 1

    def spectrum(self, samples: np.ndarray) -> np.ndarray:
        """``c_q = sum_j samples_j exp(-i q theta_j) / N``, all ``N`` bins, along axis 0.

        One FFT serves both :meth:`coefficients` and :meth:`galerkin_of` (the harmonic
        balance transforms its force and its Jacobians together).
        """
        return np.fft.fft(samples, axis=0) / self.samples

    def coefficients(self, c: np.ndarray) -> np.ndarray:
        """The retained coefficients, shape ``(2H + 1, ...)``, of a :meth:`spectrum`."""
        H = self.harmonics
        out = np.empty((2 * H + 1, *c.shape[1:]))
        out[0] = c[0].real
        out[1::2] = 2 * c[1 : H + 1].real
        out[2::2] = -2 * c[1 : H + 1].imag
        return out

    def project(self, samples: np.ndarray) -> np.ndarray:
        """Fourier coefficients of time samples along axis 0.

        Parameters
        ----------
        samples : ndarray, shape (N, ...)
            One period, sampled at ``theta_j = 2 pi j / N``.

        Returns
        -------
        ndarray, shape (2H + 1, ...)
            The coefficients of the retained harmonics (layout of the module docstring).
        """
        return self.coefficients(self.spectrum(np.asarray(samples, dtype=float)))

    def galerkin(self, a: np.ndarray) -> np.ndarray:
        """Galerkin matrices of time-varying scalars ``y(t) -> a(t) y(t)``.

        Parameters
        ----------
        a : ndarray, shape (N, ...)
            One period of each scalar, sampled at ``theta_j``.

        Returns
        -------
        ndarray, shape (2H + 1, 2H + 1, ...)
            ``P`` with ``project(a * (Gamma @ y)) == P @ y`` for every coefficient vector
            ``y``. A product of harmonics ``j`` and ``k`` holds harmonics ``j + k`` and
            ``|j - k|``, so ``P`` is read off the discrete Fourier coefficients ``c_q`` of
            ``a`` (indices modulo ``N``, so aliasing is kept exactly as in ``project``): two
            gathers of ``c`` instead of ``(2H + 1)^2 N`` products.
        """
        return self.galerkin_of(self.spectrum(np.asarray(a, dtype=float)))

    def galerkin_of(self, c: np.ndarray) -> np.ndarray:
        """:meth:`galerkin` from the :meth:`spectrum` ``c`` of ``a``."""
        v = np.concatenate((c.real, c.imag))
        first, second, w1, w2 = self._gather
        shape = (self.size, self.size) + (1,) * (c.ndim - 1)
        return w1.reshape(shape) * v[first] + w2.reshape(shape) * v[second]


def _gather(H: int, N: int):
    """``P[g, h] = w1 v[first] + w2 v[second]``, ``v = [Re c, Im c]`` (length ``2N``).

    With ``c_q = sum_t a_t exp(-i q theta_t) / N`` and the products of the basis functions
    (``2 cos j cos k = cos(j - k) + cos(j + k)`` and its sine forms)::

        P[0, 0] = Re c_0,    P[0, cos k] = Re c_k,   P[0, sin k] = -Im c_k,
        P[cos j, 0] = 2 Re c_j,                      P[sin j, 0] = -2 Im c_j,
        P[cos j, cos k] = Re c_(j-k) + Re c_(j+k),   P[cos j, sin k] = -Im c_(j+k) - Im c_(k-j),
        P[sin j, cos k] = -Im c_(j+k) - Im c_(j-k),  P[sin j, sin k] = Re c_(j-k) - Re c_(j+k).
    """
    m = 2 * H + 1
    first = np.zeros((m, m), dtype=np.intp)
    second = np.zeros((m, m), dtype=np.intp)
    w1, w2 = np.zeros((m, m)), np.zeros((m, m))
    k = np.arange(1, H + 1)
    cos, sin = 2 * k - 1, 2 * k
    w1[0, 0] = 1.0
    first[0, cos], w1[0, cos] = k, 1.0
    first[0, sin], w1[0, sin] = N + k, -1.0
    first[cos, 0], w1[cos, 0] = k, 2.0
    first[sin, 0], w1[sin, 0] = N + k, -2.0
    j, kk = np.meshgrid(k, k, indexing="ij")
    plus, minus = (j + kk) % N, (j - kk) % N
    rows_c, rows_s = (2 * j - 1), (2 * j)
    cols_c, cols_s = (2 * kk - 1), (2 * kk)
    first[rows_c, cols_c], w1[rows_c, cols_c] = minus, 1.0
    second[rows_c, cols_c], w2[rows_c, cols_c] = plus, 1.0
    first[rows_c, cols_s], w1[rows_c, cols_s] = N + plus, -1.0
    second[rows_c, cols_s], w2[rows_c, cols_s] = N + (-minus) % N, -1.0
    first[rows_s, cols_c], w1[rows_s, cols_c] = N + plus, -1.0
    second[rows_s, cols_c], w2[rows_s, cols_c] = N + minus, -1.0
    first[rows_s, cols_s], w1[rows_s, cols_s] = minus, 1.0
    second[rows_s, cols_s], w2[rows_s, cols_s] = plus, -1.0
    for a in (first, second, w1, w2):
        a.setflags(write=False)
    return first, second, w1, w2

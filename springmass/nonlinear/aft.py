"""Alternating frequency-time (AFT): Fourier coefficients to time samples and back.

A periodic signal of angular frequency ``omega`` truncated to ``H`` harmonics is held as real
coefficients ``Z`` of shape ``(2H + 1, n)`` [unit of the signal], axis order
``[harmonic, dof]``: row 0 is the mean, row ``2k - 1`` the ``cos(k omega t)`` and row ``2k``
the ``sin(k omega t)`` coefficient (``k = 1..H``). Flattened (``Z.ravel()``) the index is
``row * n + dof``, the layout of every harmonic-balance vector and matrix in this package.

The nonlinear force is evaluated on ``N`` equally spaced samples of one period,
``theta_j = 2 pi j / N``, and projected back with ``numpy.fft.rfft``. The projection of a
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
        for a in (gamma, D):
            a.setflags(write=False)
        object.__setattr__(self, "synthesis", gamma)
        object.__setattr__(self, "derivative", D)

    @property
    def size(self) -> int:
        """``2H + 1``, the number of coefficient rows."""
        return 2 * self.harmonics + 1

    def project(self, samples: np.ndarray) -> np.ndarray:
        """Fourier coefficients of time samples, by ``rfft`` along axis 0.

        Parameters
        ----------
        samples : ndarray, shape (N, ...)
            One period, sampled at ``theta_j = 2 pi j / N``.

        Returns
        -------
        ndarray, shape (2H + 1, ...)
            The coefficients of the retained harmonics (layout of the module docstring).
        """
        H = self.harmonics
        c = np.fft.rfft(samples, axis=0)[: H + 1] / self.samples
        out = np.empty((2 * H + 1, *samples.shape[1:]))
        out[0] = c[0].real
        out[1::2] = 2 * c[1:].real
        out[2::2] = -2 * c[1:].imag
        return out

    def project_all(
        self, vectors: list[np.ndarray], fields: list[np.ndarray]
    ) -> tuple[list[np.ndarray], list[np.ndarray]]:
        """Coefficients of signals and Galerkin matrices of time-varying maps, in one FFT.

        Parameters
        ----------
        vectors : list of ndarray, shape (N, n) each
            Signals sampled on the period.
        fields : list of ndarray, shape (N, n, n) each
            Maps ``y(t) -> A(t) y(t)`` sampled on the period (e.g. element Jacobians).

        Returns
        -------
        coefficients : list of ndarray, shape ((2H + 1) n,) each
            ``project(signal).ravel()``.
        operators : list of ndarray, shape ((2H + 1) n, (2H + 1) n) each
            ``P`` with ``project(A(t) (Gamma @ Y)).ravel() == P @ Y.ravel()``: column
            ``(g, j)`` is the projection of ``A[:, :, j] * Gamma[:, g]``.
        """
        N, m = self.samples, self.size
        gamma = self.synthesis[:, None, :, None]
        columns = [v for v in vectors] + [(a[:, :, None, :] * gamma).reshape(N, -1) for a in fields]
        c = self.project(np.concatenate(columns, axis=1))
        out, start = [], 0
        for a in columns:
            out.append(c[:, start : start + a.shape[1]])
            start += a.shape[1]
        k = len(vectors)
        coefficients = [a.ravel() for a in out[:k]]
        operators = [a.reshape(m * f.shape[1], m * f.shape[1]) for a, f in zip(out[k:], fields)]
        return coefficients, operators

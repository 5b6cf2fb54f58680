"""Modes and response zeros of a system with diagonal ``M`` and tridiagonal ``K`` (a chain),
from symmetric tridiagonal eigenproblems: ``O(n^2)`` work, never an ``n x n`` dense
factorisation.

With ``D = M^-1/2`` (diagonal), ``K phi = lambda M phi`` is the symmetric tridiagonal
problem ``(D K D) y = lambda y``, ``phi = D y`` (``scipy.linalg.eigh_tridiagonal``).
For a load on one DOF ``l``, the response of DOF ``j`` of the undamped chain is
``X_j = F_l (K - lambda M)^-1_{jl}``, and the inverse of a tridiagonal matrix has
``(A^-1)_{jl} = (-1)^{j+l} a_{l,l+1} ... a_{j-1,j} det A[:lo, :lo] det A[hi+1:, hi+1:]
/ det A`` (``lo = min(j, l)``, ``hi = max(j, l)``, 0-based): its zeros are the natural
frequencies of the two sub-chains left of ``lo`` and right of ``hi``, when every link
between them is a spring (else ``X_j`` is zero undamped, and the general method is used).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from ..system import LinearSystem, Tridiagonal
from .banded import matrix_bandwidth

#: Chain-like systems of more DOF than this take their response zeros from their sub-chains
#: (:func:`chain_zeros`, ``O(n^2)``) instead of the ``O(n^3)`` QZ of the bordered pencil;
#: smaller ones keep QZ, and so the notches of earlier versions to the bit (the two agree
#: to rounding, which moves a refined notch by ~1e-10 relative).
LARGE_CHAIN_DOF = 20


def is_chain_like(M: np.ndarray, K: np.ndarray, C: np.ndarray) -> bool:
    """Whether ``M`` is diagonal and ``K``, ``C`` tridiagonal (with ``n >= 2``)."""
    return M.shape[0] >= 2 and matrix_bandwidth(M) == 0 and matrix_bandwidth(K, C) <= 1


def tridiagonal_bands(
    system: LinearSystem,
) -> tuple[Tridiagonal, Tridiagonal, Tridiagonal] | None:
    """``M``, ``C``, ``K`` of a chain-like system (:func:`is_chain_like`) as bands, without
    an ``n x n`` array for a chain built by :meth:`LinearSystem.chain`; else None."""
    if system.n_dof < 2:
        return None
    if system.bands is not None:
        return system.bands
    M, C, K = system.M, system.C, system.K
    if not is_chain_like(M, K, C):
        return None
    return tuple(Tridiagonal(np.diagonal(a).copy(), np.diagonal(a, 1).copy()) for a in (M, C, K))


def _scaled(M: Tridiagonal, K: Tridiagonal, start: int, stop: int):
    """Diagonal and off-diagonal of ``D K D`` on rows ``start:stop``."""
    s = 1.0 / np.sqrt(M.main[start:stop])
    d = K.main[start:stop] * s * s
    e = K.off[start : stop - 1] * s[:-1] * s[1:]
    return d, e


def chain_eigenpairs(M: Tridiagonal, K: Tridiagonal) -> tuple[np.ndarray, np.ndarray]:
    """``(lambda, Phi)``: ``omega_n^2`` [rad^2/s^2] ascending, shape (n,), and mass-normalised
    mode shapes as columns [kg^-1/2], shape (n, n), of the bands of a diagonal ``M`` and a
    tridiagonal ``K``."""
    d, e = _scaled(M, K, 0, M.main.size)
    lam, y = scipy.linalg.eigh_tridiagonal(d, e, check_finite=False)
    return lam, y / np.sqrt(M.main)[:, None]


#: Chains of more masses than this get their mode shapes a block at a time, by inverse
#: iteration (:func:`chain_mode_shapes`), never as one ``n x n`` array (72 MB at 3,000).
BLOCKED_SHAPES_DOF = 2000
#: Steps of inverse iteration: the first leaves ``eps ||T|| / gap`` of the other modes,
#: the second its square.
INVERSE_STEPS = 2


def chain_mode_shapes(M: Tridiagonal, K: Tridiagonal, lam: np.ndarray) -> np.ndarray:
    """Mass-normalised mode shapes [kg^-1/2], shape (n, len(lam)), of the eigenvalues
    ``lam`` [rad^2/s^2] (from :func:`chain_eigenvalues`) of a diagonal ``M`` and a
    tridiagonal ``K``, by inverse iteration on ``D K D - lam I`` (one stacked LAPACK
    ``dgtsv`` a step; ``O(n)`` a mode). Eigenvalues closer than 1e-9 (relative) are one
    repeated eigenvalue: their shapes are made orthogonal (a basis of its space)."""
    d, e = _scaled(M, K, 0, M.main.size)
    n, b = d.size, lam.size
    scale = float(np.max(np.abs(d)) + 2.0 * np.max(np.abs(e), initial=0.0))  # ||T||
    # a fixed start per mode (never orthogonal to its shape by symmetry, as ones can be)
    y = np.random.default_rng(0).uniform(0.5, 1.5, (b, n))
    shift = lam.astype(float).copy()
    off = np.zeros((b, n))
    off[:, :-1] = e
    for _ in range(INVERSE_STEPS):
        for _attempt in range(3):
            diag = (d[None, :] - shift[:, None]).reshape(-1)
            lower, upper = off.reshape(-1)[:-1].copy(), off.reshape(-1)[:-1].copy()
            *_, x, info = scipy.linalg.lapack.dgtsv(lower, diag, upper, y.reshape(-1))
            if info == 0:
                break
            shift = shift - 4.0 * np.finfo(float).eps * scale  # an exact zero pivot
        else:  # three shifts, each an exact zero pivot: no shape, rather than a wrong one
            raise ValueError("inverse iteration met an exact zero pivot at every shift")
        y = x.reshape(b, n)
        y /= np.max(np.abs(y), axis=1, keepdims=True)
    start = 0
    for i in range(1, b + 1):  # repeated eigenvalues: an orthonormal basis of their space
        if i == b or lam[i] - lam[start] > 2e-9 * abs(lam[i]):
            if i - start > 1:
                y[start:i] = np.linalg.qr(y[start:i].T)[0].T
            start = i
    y /= np.linalg.norm(y, axis=1, keepdims=True)
    return y.T / np.sqrt(M.main)[:, None]


def soft_eigenvalues(chain, lam: np.ndarray, count: int) -> np.ndarray:
    """The lowest ``count`` of a held chain's eigenvalues ``lam`` [rad^2/s^2] (ascending,
    from :func:`chain_eigenvalues`) to the chain's own digits, by multisection on
    Sylvester's inertia of ``K - lambda M`` from its elements.

    The pivots of ``K - lambda M`` are ``g_i + k_{i+1}``, with ``g_0 = k_0 - lambda m_0`` and
    ``g_i = k_i g_{i-1} / (g_{i-1} + k_i) - lambda m_i`` (the series form of
    :mod:`~springmass.frequency.chain_entries`): their negative count is the number of
    eigenvalues below ``lambda``, decided on the springs themselves, where ``K``'s
    ``k_i + k_{i+1}`` rounds a soft mount under stiff links away (an eigenvalue of the
    tridiagonal problem is then off by ``eps lambda_max``). ``chain`` is the chain's
    ``ChainElements``, held by a wall (every eigenvalue positive)."""
    masses, springs = chain.masses, chain.springs
    n, walls = masses.size, springs.size > masses.size
    points = 32  # a round cuts each bracket 33-fold; ~10 rounds to rounding

    def below(x: np.ndarray) -> np.ndarray:  # eigenvalues below each x, shape as x
        g = springs[0] - x * masses[0]
        count_ = np.zeros(x.shape, dtype=int)
        for i in range(1, n):
            pivot = g + springs[i]
            count_ += pivot < 0
            pivot = np.where(pivot == 0, np.finfo(float).tiny, pivot)
            g = springs[i] * g / pivot - x * masses[i]
        return count_ + ((g + springs[n] if walls else g) < 0)

    # brackets: the tridiagonal eigenvalues are within a few n eps lambda_max of these
    slack = 8.0 * n * np.finfo(float).eps * float(lam[-1])
    lo = np.zeros(count)
    hi = np.maximum(lam[:count], 0.0) + slack
    order = np.arange(count)
    short = below(hi) < order + 1
    while np.any(short):  # widen a bracket that misses its eigenvalue
        hi = np.where(short, 2.0 * hi, hi)
        short = below(hi) < order + 1
    for _ in range(60):
        if np.all(hi - lo <= 4.0 * np.finfo(float).eps * hi):
            break
        x = lo[:, None] + (hi - lo)[:, None] * np.linspace(0.0, 1.0, points + 2)[None, 1:-1]
        counts = below(x)  # (count, points)
        # the last point with at most i eigenvalues below it, and the first with more
        last = np.sum(counts <= order[:, None], axis=1) - 1
        rows = np.arange(count)
        lo = np.where(last >= 0, x[rows, np.maximum(last, 0)], lo)
        hi = np.where(last + 1 < points, x[rows, np.minimum(last + 1, points - 1)], hi)
    return 0.5 * (lo + hi)


def chain_eigenvalues(
    M: Tridiagonal, K: Tridiagonal, indices: tuple[int, int] | None = None
) -> np.ndarray:
    """``omega_n^2`` [rad^2/s^2] ascending of the bands of a diagonal ``M`` and a tridiagonal
    ``K`` (no eigenvectors): all n, or those of ``indices`` ``(first, last)`` (0-based,
    inclusive; by bisection, ``O(n)`` each)."""
    d, e = _scaled(M, K, 0, M.main.size)
    if indices is None:
        return scipy.linalg.eigvalsh_tridiagonal(d, e, check_finite=False)
    return scipy.linalg.eigvalsh_tridiagonal(
        d, e, select="i", select_range=indices, check_finite=False
    )


def chain_zeros(M: Tridiagonal, K: Tridiagonal, force: np.ndarray, j: int) -> list[float] | None:
    """The real ``omega >= 0`` [rad/s] (ascending, with repetitions) where the undamped
    ``X_j`` of a load on one DOF is zero, or None when the sub-chain rule does not apply
    (a load on several DOFs, or a link without a spring between the load and ``j``)."""
    loaded = np.flatnonzero(force)
    if loaded.size != 1:
        return None
    lo, hi = sorted((int(loaded[0]), j))
    if np.any(K.off[lo:hi] == 0):
        return None
    lam = []
    for start, stop in ((0, lo), (hi + 1, M.main.size)):
        if stop - start == 1:
            d, _ = _scaled(M, K, start, stop)
            lam.append(d)
        elif stop - start > 1:
            lam.append(scipy.linalg.eigvalsh_tridiagonal(*_scaled(M, K, start, stop)))
    if not lam:
        return []
    values = np.sort(np.concatenate(lam))
    return [float(w) for w in np.sqrt(np.maximum(values, 0.0))]


def band_norm(band) -> float:
    """Infinity norm of a symmetric tridiagonal matrix given by its bands."""
    rows = np.abs(band.main)
    rows[:-1] += np.abs(band.off)
    rows[1:] += np.abs(band.off)
    return float(np.max(rows))

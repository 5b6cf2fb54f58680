"""Iterative refinement of a solve, with residuals computed as if in twice the precision.

Used by :class:`~springmass.frequency.stiffness.DynamicStiffness` where forming
``K - omega^2 M`` in floating point rounds away digits the solution depends on (a soft mount
under stiff links); each function takes the engine.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from .banded import matrix_bandwidth
from .chain import chain_residual
from .chain_modes import chain_eigenvalues, tridiagonal_bands
from .residual import diagonal_residual

#: Iterative refinement (with residuals in twice the precision) is used when the highest
#: natural frequency exceeds this many times the lowest: ``K - omega^2 M`` is then formed
#: with an error up to ``eps (omega_max / omega_min)^2`` relative to the solution (a 1 N/m
#: mount under 1e12 N/m links loses 1e-4), and each step gains that factor.
REFINE_SPREAD = 1e3
#: Most refinement steps per frequency.
REFINE_STEPS = 4

_EPS = np.finfo(float).eps


def refines(engine) -> bool:
    """Whether ``engine``'s solves need refinement: its natural frequencies span more than
    :data:`REFINE_SPREAD` (a soft mount under stiff links), so that forming
    ``K - omega^2 M`` in floating point rounds away digits the solution depends on; or,
    for a chain, two springs (or dampers) meeting at a mass differ by more than that
    factor, so that their sum in ``K`` (``C``) rounds the smaller one."""
    if engine.elements is not None:
        for values in (engine.elements.springs, engine.elements.dampers):
            pairs = np.stack([values[:-1], values[1:]])
            small, big = np.min(pairs, axis=0), np.max(pairs, axis=0)
            if np.any((small > 0) & (big > REFINE_SPREAD * small)):
                return True
    if engine._modes is not None:
        lowest, highest = engine._modes.lowest**2, engine._modes.highest**2
    else:  # the eigenvalues omega^2 alone: no modes wanted here
        lam = _eigenvalues(engine)
        positive = lam[lam > _EPS * max(float(lam[-1]), 0.0) * engine.n]
        lowest = float(positive[0]) if positive.size else 0.0
        highest = float(lam[-1])
    return bool(lowest > 0 and highest > REFINE_SPREAD**2 * lowest)


def _eigenvalues(engine) -> np.ndarray:
    """``omega_n^2`` [rad^2/s^2] ascending: all, or for a chain (from its bands) the
    lowest ones and the highest, which is all :func:`refines` needs."""
    bands = tridiagonal_bands(engine.system) if engine.chain_like else None
    if bands is None:
        return scipy.linalg.eigh(engine.K, engine.M, eigvals_only=True)
    # the lowest (a zero per stretch the springs cut off, then the lowest positive)
    # and the highest: bisection, no O(n^2) for all n
    n, cuts = engine.n, int(np.count_nonzero(bands[2].off == 0))
    low = chain_eigenvalues(bands[0], bands[2], (0, min(n - 1, cuts + 1)))
    return np.concatenate([low, chain_eigenvalues(bands[0], bands[2], (n - 1, n - 1))])


def residual(engine, omega: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``F - A(omega) x`` for ``x`` of shape (k, n), as if in twice the working precision.

    ``A = K - omega^2 M + i omega C`` is never rounded: its entries and every product
    with ``x`` are kept as unevaluated sums ``hi + lo`` (error-free transformations:
    Dekker's product, Knuth's sum), so the residual is exact to about ``eps |r| +
    eps^2 |A| |x|``, what iterative refinement needs to give ``x`` the digits of the
    exact solution wherever the problem is well conditioned. A chain's residual is that
    of its elements (:func:`~springmass.frequency.chain.chain_residual`).
    """
    if engine.elements is not None:
        return chain_residual(engine.elements, engine.force, omega, x)
    return diagonal_residual(_offsets(engine), engine.force, omega, x)


def _offsets(engine) -> list[tuple]:
    """``(offset, K, M, C diagonals)`` of every non-zero diagonal of ``A`` (kept on the
    engine)."""
    if engine._diagonal_list is None:
        p = matrix_bandwidth(engine.M, engine.C, engine.K)
        engine._diagonal_list = [
            (o, *(np.diagonal(a, o).copy() for a in (engine.K, engine.M, engine.C)))
            for o in range(-p, p + 1)
        ]
    return engine._diagonal_list


def refined(engine, omega: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``x`` after up to :data:`REFINE_STEPS` steps of iterative refinement (finite rows)."""
    ok = np.all(np.isfinite(x), axis=1)
    if not ok.any():
        return x
    w, y = omega[ok], x[ok]
    for _ in range(REFINE_STEPS):
        step = engine._solve(w, residual(engine, w, y))
        if not np.all(np.isfinite(step)):
            break
        y = y + step
        if np.max(np.abs(step)) <= 4.0 * _EPS * np.max(np.abs(y)):
            break
    x = x.copy()
    x[ok] = y
    return x

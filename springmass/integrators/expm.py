"""The matrix exponential: balancing, then scaling and squaring with the [13/13] Pade approximant.

This is the algorithm of N. J. Higham, "The scaling and squaring method for the matrix
exponential revisited", SIAM J. Matrix Anal. Appl. 26 (2005) 1179-1193 (the one
MATLAB's ``expm`` used), vectorised over a stack of matrices, after the diagonal balancing
of B. N. Parlett and C. Reinsch (Numer. Math. 13 (1969) 293-304), as R's ``expm`` and
Julia's ExponentialUtilities do by default. Balancing matters here:
a state ``(x, v)`` mixes units, so ``A = [[0, 1], [-w^2, 0]]`` has a 1-norm ``w`` times its
spectral radius, and without balancing the scaling is chosen from that inflated norm and
the squaring phase loses digits (measured: 10 of them at ``w = 1e5``, ``h = 0.01``).

It is here rather than ``scipy.linalg.expm`` because importing scipy.linalg costs ~0.1 s,
a tenth of the one-second budget of ``springmass run``, while every run needs its exact
reference; the tests check it against ``scipy.linalg.expm`` and against closed forms.

Pure core: numpy only.
"""

from __future__ import annotations

from math import factorial

import numpy as np

#: Degree of the diagonal Pade approximant.
PADE_DEGREE = 13
#: Largest 1-norm for which the [13/13] approximant's backward error is below the unit
#: roundoff 2^-53 (Higham 2005); a matrix is halved until its norm is below it.
THETA_13 = 5.371920351148152
#: Balancing sweeps at most (each halves the imbalance or stops; 2-4 suffice in practice).
MAX_BALANCING_SWEEPS = 32
#: Matrix entries per stack chunk: a stack is exponentiated a few matrices at a time, so the
#: ~10 temporaries of the same size stay at 32 MB each (a 1000-DOF state matrix is 32 MB).
CHUNK_ELEMENTS = 2**22
#: Numerator coefficients ``c_j = (2m - j)! m! / ((2m)! j! (m - j)!)`` of the approximant
#: ``r(A) = q(-A)^-1 q(A)``, ``q(A) = sum_j c_j A^j``, ``m = 13``.
PADE_13 = np.array(
    [
        factorial(2 * PADE_DEGREE - j)
        * factorial(PADE_DEGREE)
        / (factorial(2 * PADE_DEGREE) * factorial(j) * factorial(PADE_DEGREE - j))
        for j in range(PADE_DEGREE + 1)
    ]
)


def expm(A: np.ndarray) -> np.ndarray:
    """``exp(A)`` of each matrix of a stack.

    Parameters
    ----------
    A : array_like, shape (..., d, d)
        Real matrices with finite entries.

    Returns
    -------
    ndarray, shape (..., d, d)
        ``exp(A)`` to a relative backward error of about the unit roundoff.

    Notes
    -----
    Each matrix is balanced, ``B = D^-1 A D`` (:func:`balancing_exponents`), scaled by
    ``2^-s`` with the smallest ``s >= 0`` that brings its 1-norm below :data:`THETA_13`, its
    [13/13] Pade approximant is formed with six matrix products and one solve, the result
    is squared ``s`` times and ``exp(A) = D exp(B) D^-1``. Every scaling is by a power of
    two, so none of them rounds.
    """
    A = np.asarray(A, dtype=float)
    if A.ndim < 2 or A.shape[-1] != A.shape[-2]:
        raise ValueError(f"`A` must be a stack of square matrices; got shape {A.shape}")
    if not np.all(np.isfinite(A)):
        raise ValueError("`A` must contain only finite numbers")
    if A.size == 0:
        return A.copy()
    d = A.shape[-1]
    flat = A.reshape(-1, d, d)
    out = np.empty_like(flat)
    per_chunk = max(1, CHUNK_ELEMENTS // (d * d))
    for start in range(0, len(flat), per_chunk):
        out[start : start + per_chunk] = _expm_stack(flat[start : start + per_chunk])
    return out.reshape(A.shape)


def _expm_stack(A: np.ndarray) -> np.ndarray:
    """:func:`expm` of a stack of shape (k, d, d)."""
    e = balancing_exponents(A)
    A = np.ldexp(A, e[:, None, :] - e[:, :, None])
    norm = np.abs(A).sum(axis=-2).max(axis=-1, initial=0.0)
    with np.errstate(divide="ignore"):
        s = np.maximum(np.ceil(np.log2(norm / THETA_13)), 0.0).astype(int)
    X = np.ldexp(A, -s[:, None, None])
    c = PADE_13
    eye = np.broadcast_to(np.eye(A.shape[-1]), A.shape)
    X2 = X @ X
    X4 = X2 @ X2
    X6 = X4 @ X2
    U = X @ (
        X6 @ (c[13] * X6 + c[11] * X4 + c[9] * X2) + c[7] * X6 + c[5] * X4 + c[3] * X2 + c[1] * eye
    )
    V = X6 @ (c[12] * X6 + c[10] * X4 + c[8] * X2) + c[6] * X6 + c[4] * X4 + c[2] * X2 + eye
    R = np.linalg.solve(V - U, V + U)
    for k in range(int(s.max(initial=0))):
        square = s > k
        R[square] = R[square] @ R[square]
    return np.ldexp(R, e[:, :, None] - e[:, None, :])


def balancing_exponents(A: np.ndarray) -> np.ndarray:
    """Integers ``e`` such that ``D^-1 A D``, ``D = diag(2^e)``, has balanced rows and columns.

    Parameters
    ----------
    A : ndarray, shape (k, d, d)

    Returns
    -------
    ndarray of int, shape (k, d)

    Notes
    -----
    Parlett-Reinsch iteration with 1-norms, as LAPACK's ``gebal`` scales: for each index
    ``i`` in turn, the off-diagonal 1-norms ``c`` of column ``i`` and ``r`` of row ``i``
    are equalised by the power of two ``f`` nearest ``sqrt(r / c)``, taken only when it
    reduces ``c + r`` by 5% or more. Indices with an empty row or column are left alone.
    """
    B = np.abs(A)
    k, d, _ = B.shape
    diagonal = np.arange(d)
    B[:, diagonal, diagonal] = 0.0
    e = np.zeros((k, d), dtype=int)
    for _ in range(MAX_BALANCING_SWEEPS):
        changed = False
        for i in range(d):
            c, r = B[:, :, i].sum(axis=1), B[:, i, :].sum(axis=1)
            usable = (c > 0.0) & (r > 0.0)
            with np.errstate(divide="ignore", invalid="ignore"):
                step = np.where(usable, np.round(0.5 * np.log2(r / c)), 0.0).astype(int)
            f = np.ldexp(1.0, step)
            step[c * f + r / f >= 0.95 * (c + r)] = 0
            if np.any(step):
                changed = True
                B[:, :, i] = np.ldexp(B[:, :, i], step[:, None])
                B[:, i, :] = np.ldexp(B[:, i, :], -step[:, None])
                e[:, i] += step
        if not changed:
            break
    return e

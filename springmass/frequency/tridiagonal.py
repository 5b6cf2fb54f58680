"""Tridiagonal solves, vectorised over frequency."""

from __future__ import annotations

import numpy as np
from scipy.linalg import lapack

from .double_double import complex_array


def _gtsv_batched(dl: np.ndarray, d: np.ndarray, du: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Tridiagonal solve with partial pivoting, vectorised over the last axis.

    The algorithm of LAPACK ``?gtsv`` (elimination with row interchanges, one fill-in
    super-super-diagonal; rows are exchanged where ``|dl| > |d|``), looping over the ``n``
    rows and vectorised over ``k`` systems. Without the interchanges (plain Thomas) a zero or
    tiny leading pivot, which ``K - omega^2 M`` has at the natural frequencies of its leading
    sub-chains, would ruin the solution.

    Parameters
    ----------
    dl, du : ndarray, shape (n - 1, k), complex
        Sub- and super-diagonals (``A[i + 1, i]``, ``A[i, i + 1]``); overwritten.
    d : ndarray, shape (n, k), complex
        Diagonal; overwritten.
    b : ndarray, shape (n, k), complex
        Right-hand sides; overwritten by the solutions, which are returned.
    """
    n, k = d.shape
    du = np.concatenate([du, np.zeros((1, k), dtype=complex)])
    du2 = np.zeros((n, k), dtype=complex)
    for i in range(n - 1):
        swap = np.abs(dl[i]) > np.abs(d[i])
        if swap.any():  # rows i, i + 1 exchanged where the sub-diagonal is larger
            piv, oth = np.where(swap, dl[i], d[i]), np.where(swap, d[i], dl[i])
            p1, o1 = np.where(swap, d[i + 1], du[i]), np.where(swap, du[i], d[i + 1])
            p2, o2 = np.where(swap, du[i + 1], 0.0), np.where(swap, 0.0, du[i + 1])
            pb, ob = np.where(swap, b[i + 1], b[i]), np.where(swap, b[i], b[i + 1])
            mult = oth / piv
            d[i], du[i], du2[i], b[i] = piv, p1, p2, pb
            d[i + 1] = o1 - mult * p1
            du[i + 1] = o2 - mult * p2
            b[i + 1] = ob - mult * pb
        else:
            mult = dl[i] / d[i]
            d[i + 1] -= mult * du[i]
            b[i + 1] -= mult * b[i]
    b[n - 1] /= d[n - 1]
    b[n - 2] = (b[n - 2] - du[n - 2] * b[n - 1]) / d[n - 2]
    for i in range(n - 3, -1, -1):
        b[i] = (b[i] - du[i] * b[i + 1] - du2[i] * b[i + 2]) / d[i]
    return b


#: Entries of the diagonals built at once for the per-frequency LAPACK loop.
_BLOCK_ENTRIES = 1 << 14


def _batched_thomas_is_cheaper(n: int, k: int) -> bool:
    """Cost model [us] measured on numpy 2 / LAPACK: vectorised loop over the DOFs versus one
    LAPACK ``zgtsv`` call per frequency."""
    return n * (20.0 + 0.085 * k) < k * (3.0 + 0.03 * n)


def solve_tridiagonal(diagonals, omega: np.ndarray, w2: np.ndarray, rhs) -> np.ndarray:
    """``A(omega[i])^-1 rhs[i]``, shape (k, n), from the ``(sub, main, super) x (K, M, C)``
    diagonals, by whichever of the two pivoted eliminations the cost model favours."""
    (kl, ml, cl), (kd, md, cd), (ku, mu, cu) = diagonals
    n, k = kd.size, omega.size
    if _batched_thomas_is_cheaper(n, k):
        col_w, col_w2 = omega[None, :], w2[None, :]
        dl = complex_array(kl[:, None] - col_w2 * ml[:, None], col_w * cl[:, None])
        d = complex_array(kd[:, None] - col_w2 * md[:, None], col_w * cd[:, None])
        du = complex_array(ku[:, None] - col_w2 * mu[:, None], col_w * cu[:, None])
        return _gtsv_batched(dl, d, du, np.array(rhs.T, dtype=complex)).T
    out = np.empty((k, n), dtype=complex)
    block = max(1, _BLOCK_ENTRIES // n)  # the diagonals of a few frequencies at a time
    for start in range(0, k, block):  # stay in cache: (k, n) arrays cost more than the solves
        sl = slice(start, start + block)
        _gtsv_stacked(diagonals, omega[sl], w2[sl], rhs[sl], out[sl])
    return out


def _gtsv_stacked(diagonals, omega: np.ndarray, w2: np.ndarray, rhs, out=None) -> np.ndarray:
    """:func:`solve_tridiagonal` by one LAPACK ``zgtsv`` call for all ``b`` frequencies,
    into ``out`` (b, n) (C-contiguous) when given.

    The ``b`` matrices side by side are one tridiagonal matrix of ``b n`` rows whose
    couplings between blocks are zero: ``zgtsv`` eliminates nothing across them and
    exchanges no rows there, so each block gets the operations of its own call (to the
    bit), without ``b`` calls from Python. A frequency at which the matrix is singular
    stops the elimination (``info > 0``): the block is then solved one call per frequency.
    """
    sub, (kd, md, cd), sup = diagonals
    b, n = omega.size, kd.size
    row_w, row_w2 = omega[:, None], w2[:, None]
    # Every array is written in place and handed to zgtsv to overwrite: building them
    # costs more than the solve.
    d = np.empty((b, n), dtype=complex)
    _entries_into(d, kd, md, cd, row_w, row_w2)
    dl = np.empty((b, n), dtype=complex)
    _entries_into(dl[:, :-1], *sub, row_w, row_w2)
    dl[:, -1] = 0.0  # the zero coupling to the next block
    # a symmetric matrix's two off-diagonals are one (DynamicStiffness passes it twice)
    du = dl.copy() if sup is sub else np.empty((b, n), dtype=complex)
    if sup is not sub:
        _entries_into(du[:, :-1], *sup, row_w, row_w2)
        du[:, -1] = 0.0
    x = np.empty((b, n), dtype=complex) if out is None else out
    x[...] = rhs
    dl, du = dl.reshape(-1)[:-1], du.reshape(-1)[:-1]
    *_, solved, info = lapack.zgtsv(dl, d.reshape(-1), du, x.reshape(-1), 1, 1, 1, 1)
    if info != 0:
        x[...] = _gtsv_each(diagonals, omega, w2, rhs)
    elif not np.shares_memory(solved, x):  # overwritten in place, unless LAPACK copied
        x[...] = solved.reshape(b, n)
    return x


def _entries_into(out, k, m, c, row_w, row_w2) -> None:
    """``out <- (k - omega^2 m) + i (omega c)``, shape (b, len(k)), with the operations
    (and so the rounding) of :func:`~springmass.frequency.double_double.complex_array`
    of the same expressions."""
    np.multiply(row_w2, m, out=out.real)
    np.subtract(k, out.real, out=out.real)
    np.multiply(row_w, c, out=out.imag)


def _gtsv_each(diagonals, omega: np.ndarray, w2: np.ndarray, rhs) -> np.ndarray:
    """:func:`solve_tridiagonal` by one LAPACK ``zgtsv`` call per frequency (``inf`` where
    the matrix is singular)."""
    (kl, ml, cl), (kd, md, cd), (ku, mu, cu) = diagonals
    row_w, row_w2 = omega[:, None], w2[:, None]
    dl = complex_array(kl - row_w2 * ml, row_w * cl)
    d = complex_array(kd - row_w2 * md, row_w * cd)
    du = complex_array(ku - row_w2 * mu, row_w * cu)
    out = np.empty(d.shape, dtype=complex)
    for i in range(d.shape[0]):
        *_, x, info = lapack.zgtsv(dl[i], d[i], du[i], rhs[i], 1, 1, 1, 0)
        out[i] = x if info == 0 else np.inf
    return out

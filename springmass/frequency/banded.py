"""Banded systems: the band structure of the matrices, and a banded solve per frequency."""

from __future__ import annotations

import numpy as np
import scipy.linalg

from .double_double import complex_array


def matrix_bandwidth(*matrices: np.ndarray) -> int:
    rows, cols = np.nonzero(np.logical_or.reduce([a != 0 for a in matrices]))
    return int(np.max(np.abs(rows - cols))) if rows.size else 0


def band_storage(a: np.ndarray, p: int) -> np.ndarray:
    """LAPACK band storage ``ab[p + i - j, j] = a[i, j]``, shape (2p + 1, n)."""
    n = a.shape[0]
    ab = np.zeros((2 * p + 1, n))
    for offset in range(-p, p + 1):  # diagonal a[i, i + offset]
        diag = np.diagonal(a, offset)
        if offset >= 0:
            ab[p - offset, offset:] = diag
        else:
            ab[p - offset, : n + offset] = diag
    return ab


def solve_banded(bands, p: int, omega: np.ndarray, w2: np.ndarray, rhs) -> np.ndarray:
    """``A(omega[i])^-1 rhs[i]``, shape (k, n), from the band storage of ``K``, ``M``, ``C``
    (half-bandwidth ``p``), one LAPACK banded solve per frequency."""
    band_k, band_m, band_c = bands
    out = np.empty((omega.size, band_k.shape[1]), dtype=complex)
    for i, (w, ww) in enumerate(zip(omega, w2)):
        ab = complex_array(band_k - ww * band_m, w * band_c)
        try:
            out[i] = scipy.linalg.solve_banded(
                (p, p), ab, rhs[i], overwrite_ab=True, check_finite=False
            )
        except np.linalg.LinAlgError:
            out[i] = np.inf
    return out

"""Band structure of the system matrices."""

from __future__ import annotations

import numpy as np


def _bandwidth(*matrices: np.ndarray) -> int:
    rows, cols = np.nonzero(np.logical_or.reduce([a != 0 for a in matrices]))
    return int(np.max(np.abs(rows - cols))) if rows.size else 0


def _band_storage(a: np.ndarray, p: int) -> np.ndarray:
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

"""Row-wise largest amplitudes of responses ``x`` of shape (k, n): exact, and a cheap bound."""

from __future__ import annotations

import numpy as np


def row_max_abs(x: np.ndarray) -> np.ndarray:
    """``max_j |x[:, j]|`` (nan-propagating); a column loop is much faster for few columns."""
    if x.shape[1] > 8:
        return np.max(np.abs(x), axis=1)
    biggest = np.abs(x[:, 0])
    for j in range(1, x.shape[1]):
        np.maximum(biggest, np.abs(x[:, j]), out=biggest)
    return biggest


def row_bound(x: np.ndarray) -> np.ndarray:
    """``2 max_j max(|Re x_j|, |Im x_j|) >= max_j |x_j|`` of each row of ``x`` (k, n),
    nan-propagating, by reductions without temporaries."""
    if x.flags.c_contiguous:  # real and imaginary parts side by side: one (k, 2n) array
        parts = x.view(float)
        return 2.0 * np.maximum(np.max(parts, axis=1), -np.min(parts, axis=1))
    biggest = [np.maximum(np.max(p, axis=1), -np.min(p, axis=1)) for p in (x.real, x.imag)]
    return 2.0 * np.maximum(*biggest)

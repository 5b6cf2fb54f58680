"""Exact arithmetic: complex arrays from their parts, and error-free sums and products kept
as unevaluated pairs ``hi + lo`` (double-double)."""

from __future__ import annotations

import numpy as np


def complex_array(real: np.ndarray, imag: np.ndarray) -> np.ndarray:
    """``real + i imag``, parts set exactly: ``1j * inf`` would be ``nan + inf j``."""
    out = np.empty(np.broadcast_shapes(np.shape(real), np.shape(imag)), dtype=complex)
    out.real = real
    out.imag = imag
    return out


def two_sum(a, b):
    """``(s, e)`` with ``s = fl(a + b)`` and ``a + b = s + e`` exactly (Knuth)."""
    s = a + b
    t = s - a
    return s, (a - (s - t)) + (b - t)


def _split(a):
    """Dekker's split of ``a`` into two halves of 26 bits: ``a = hi + lo``."""
    c = 134217729.0 * a  # 2^27 + 1
    hi = c - (c - a)
    return hi, a - hi


def two_product(a, b):
    """``(p, e)`` with ``p = fl(a b)`` and ``a b = p + e`` exactly (Dekker, no FMA)."""
    p = a * b
    a_hi, a_lo = _split(a)
    b_hi, b_lo = _split(b)
    return p, ((a_hi * b_hi - p) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo


def dd_product(a, a_lo, b, b_lo):
    """``(a + a_lo)(b + b_lo)`` as ``(hi, lo)``, to about ``eps^2`` relative."""
    p, e = two_product(a, b)
    return p, e + a * b_lo + a_lo * b


def dd_sum(x, y):
    """``x + y`` for pairs ``(hi, lo)``, as ``(hi, lo)``."""
    s, e = two_sum(x[0], y[0])
    return s, e + x[1] + y[1]

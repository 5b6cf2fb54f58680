"""The residual ``F - A(omega) x`` of a matrix system, as if in twice the precision."""

from __future__ import annotations

import numpy as np

from .double_double import complex_array, two_product, two_sum


def diagonal_residual(offsets, force: np.ndarray, omega: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``F - A(omega) x``, shape (k, n), for ``x`` (k, n) [m] at ``omega`` (k,) [rad/s], from
    ``offsets``: ``(offset, K, M, C diagonals)`` of every non-zero diagonal of ``A``.

    The entries of ``A`` and every product with ``x`` are kept as unevaluated sums
    ``hi + lo`` (Dekker's product, Knuth's sum; see
    :meth:`~springmass.frequency.stiffness.DynamicStiffness.residual`).
    """
    n = force.size
    w = omega[:, None]
    w2, w2_lo = two_product(w, w)
    acc = [np.repeat(part[None, :], omega.size, axis=0) for part in (force.real, force.imag)]
    low = [np.zeros_like(acc[0]), np.zeros_like(acc[0])]
    xr, xi = x.real, x.imag
    for offset, k_o, m_o, c_o in offsets:
        rows = slice(max(0, -offset), n - max(0, offset))
        cols = slice(max(0, offset), n - max(0, -offset))
        product, product_lo = two_product(w2, m_o)
        real, real_lo = two_sum(k_o, -product)
        real_lo = real_lo - product_lo - w2_lo * m_o  # A_r = real + real_lo
        imag, imag_lo = two_product(w, c_o)  # A_i = imag + imag_lo
        for part, terms in (
            (0, ((real, real_lo, xr[:, cols], 1.0), (imag, imag_lo, xi[:, cols], -1.0))),
            (1, ((real, real_lo, xi[:, cols], 1.0), (imag, imag_lo, xr[:, cols], 1.0))),
        ):
            for hi, lo, xs, sign in terms:
                q, q_lo = two_product(hi, xs)
                total, err = two_sum(acc[part][:, rows], -sign * q)
                acc[part][:, rows] = total
                low[part][:, rows] += err - sign * (q_lo + lo * xs)
    return complex_array(acc[0] + low[0], acc[1] + low[1])

"""A chain (wall - k, c - m - ... - m - k, c - wall) solved from its own masses, springs and
dampers, not from ``K``, whose ``k_i + k_{i+1}`` rounds a soft spring beside a stiff one."""

from __future__ import annotations

import numpy as np

from .double_double import complex_array, dd_product, dd_sum, two_product, two_sum

#: A chain that refines is solved from its elements (:func:`solve_chain`)
#: by elimination without row exchanges; a frequency at which a pivot cancels below this
#: fraction of its two terms (a leading sub-chain near its natural frequency) is solved by
#: the pivoted elimination of the assembled matrix instead.
CHAIN_PIVOT_RTOL = 2.0**-26


def solve_chain(chain, omega: np.ndarray, rhs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``A(omega[i])^-1 rhs[i]`` of a chain from its elements, vectorised over frequency.

    Eliminating from the left wall, node ``i`` sees to its left the ground stiffness
    ``g_i`` (``g_0 = s_0 - omega^2 m_0``, ``g_{i+1} = s_{i+1} g_i / (g_i + s_{i+1}) -
    omega^2 m_{i+1}``, ``s_e = k_e + i omega c_e``: the series combination). The pivots
    ``g_i + s_{i+1}`` are those of Gaussian elimination on ``A``, but the elimination
    on ``K`` forms ``s - s^2 / (s + g)``, which cancels the digits of a soft ``g``
    beside a stiff ``s``; ``s g / (g + s)`` keeps them. Frequencies with a pivot below
    :data:`CHAIN_PIVOT_RTOL` of its terms are flagged in the returned mask, for the
    caller to solve with row exchanges; returns ``(x, exchange)``, shapes (k, n), (k,).
    """
    n = chain.masses.size
    s = complex_array(
        np.repeat(chain.springs[:, None], omega.size, axis=1), chain.dampers[:, None] * omega
    )
    inertia = -(omega * omega) * chain.masses[:, None]  # shape (n, k)
    b = np.array(rhs.T, dtype=complex)
    d = np.empty_like(b)
    g = s[0] + inertia[0]
    exchange = np.zeros(omega.size, dtype=bool)
    for i in range(n - 1):
        d[i] = g + s[i + 1]
        exchange |= ~(np.abs(d[i]) > CHAIN_PIVOT_RTOL * (np.abs(g) + np.abs(s[i + 1])))
        q = s[i + 1] / d[i]
        g = q * g + inertia[i + 1]
        b[i + 1] += q * b[i]
    d[n - 1] = g + s[n] if s.shape[0] > n else g
    b[n - 1] /= d[n - 1]
    for i in range(n - 2, -1, -1):
        b[i] = (b[i] + s[i + 1] * b[i + 1]) / d[i]
    out = b.T
    exchange |= ~np.all(np.isfinite(out), axis=1)  # a zero last pivot, or its nan
    return out, exchange


def chain_residual(chain, force: np.ndarray, omega: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``F - A(omega) x`` of a chain from its element forces, as if in twice the precision:
    ``r_i = F_i - T_i + T_{i+1} + omega^2 m_i x_i``, the tension of element ``e`` being
    ``T_e = (k_e + i omega c_e) (x_e - x_{e-1})`` (``x_{-1} = x_n = 0``, the walls).
    The deformations ``x_e - x_{e-1}`` are exact (Knuth's sum), so a 0.1 N/m spring
    beside a 1e12 N/m one keeps all its digits."""
    n, k = chain.masses.size, omega.size
    n_el = chain.springs.size
    w = omega[:, None]
    w2, w2_lo = two_product(w, w)
    wc, wc_lo = two_product(w, chain.dampers[None, :])  # omega c_e = wc + wc_lo
    springs, wall = chain.springs[None, :], np.zeros((k, 1))
    deformation = []  # (hi, lo) of the real and imaginary parts, shape (k, n_el)
    for xp in (x.real, x.imag):
        right = np.concatenate([xp, wall], axis=1)[:, :n_el]
        left = np.concatenate([wall, xp], axis=1)[:, :n_el]
        deformation.append(two_sum(right, -left))
    (dr, dr_lo), (di, di_lo) = deformation
    tension = (  # real and imaginary parts of s_e (dr + i di), s_e = k_e + i omega c_e
        dd_sum(dd_product(springs, 0.0, dr, dr_lo), dd_product(-wc, -wc_lo, di, di_lo)),
        dd_sum(dd_product(springs, 0.0, di, di_lo), dd_product(wc, wc_lo, dr, dr_lo)),
    )
    inertia = dd_product(w2, w2_lo, chain.masses[None, :], 0.0)
    pad = ((0, 0), (0, n + 1 - n_el))  # T_n = 0 without a right wall
    out = []
    for part, t, xp in zip((force.real, force.imag), tension, (x.real, x.imag)):
        t_hi, t_lo = (np.pad(a, pad) for a in t)
        acc = (np.repeat(part[None, :], k, axis=0), np.zeros((k, n)))
        acc = dd_sum(acc, (-t_hi[:, :n], -t_lo[:, :n]))
        acc = dd_sum(acc, (t_hi[:, 1:], t_lo[:, 1:]))
        acc = dd_sum(acc, dd_product(*inertia, xp, 0.0))
        out.append(acc[0] + acc[1])
    return complex_array(*out)

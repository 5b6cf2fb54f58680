"""Many systems of one shape at once: the frequency response and its peaks of a stack of
``B`` members, with numpy over the member axis instead of a loop over members.

Axis order, throughout: member first. ``M, C, K`` have shape (B, n, n) [kg, N s/m, N/m],
the force amplitude ``F`` shape (n,) [N], angular frequencies ``omega`` shape (B, P)
[rad/s], responses ``X`` shape (B, P, n) [m]. One and two DOF are solved in closed form
(Cramer's rule, a few array operations per frequency); larger members by LAPACK's batched
solve. Each member's numbers do not depend on the others in its stack, so a study's
results do not depend on how its members are batched.
"""

from __future__ import annotations

import numpy as np

#: Golden-section steps that refine a peak between grid points: each keeps 0.618 of the
#: bracket, so 60 leave 3e-13 of the two grid intervals (below double precision of omega).
REFINE_STEPS = 60
_GOLD = (np.sqrt(5.0) - 1.0) / 2.0


def stacked_response(M, C, K, F, omega) -> np.ndarray:
    """``X = (K - omega^2 M + i omega C)^-1 F`` of every member at its frequencies.

    Parameters
    ----------
    M, C, K : ndarray, shape (B, n, n)
        Each member's matrices.
    F : ndarray, shape (n,)
        The force amplitude [N], the same for every member.
    omega : ndarray, shape (B, P)
        Each member's angular frequencies [rad/s].

    Returns
    -------
    ndarray, complex, shape (B, P, n)
        The complex amplitudes [m]; ``inf`` where a member's dynamic stiffness is singular.
    """
    M, C, K = (np.asarray(a, dtype=float) for a in (M, C, K))
    F = np.asarray(F, dtype=float)
    w = np.asarray(omega, dtype=float)
    w2, n = w**2, M.shape[-1]

    def entry(i: int, j: int) -> np.ndarray:  # D_ij, shape (B, P), with no (B, P, n, n) array
        out = np.empty(w.shape, dtype=complex)
        out.real = K[:, i, j, None] - w2 * M[:, i, j, None]
        out.imag = w * C[:, i, j, None]
        return out

    with np.errstate(divide="ignore", invalid="ignore"):
        if n == 1:
            return (F[0] / entry(0, 0))[..., None]
        if n == 2:
            a, b, d = entry(0, 0), entry(0, 1), entry(1, 1)
            symmetric = all(np.array_equal(X[:, 0, 1], X[:, 1, 0]) for X in (M, C, K))
            c = b if symmetric else entry(1, 0)  # a system's matrices are: one entry less
            det = a * d - b * c
            return np.stack(((d * F[0] - b * F[1]) / det, (a * F[1] - c * F[0]) / det), axis=-1)
    D = K[:, None] - w2[..., None, None] * M[:, None] + 1j * w[..., None, None] * C[:, None]
    return np.linalg.solve(D, np.broadcast_to(F, D.shape[:-1])[..., None])[..., 0]


def stacked_peaks(M, C, K, F, omega) -> tuple[np.ndarray, np.ndarray]:
    """Every member's largest amplitude in each DOF and the frequency where it is reached.

    The largest ``|X_j|`` on the grid is refined by golden-section search between its two
    neighbouring grid points (:data:`REFINE_STEPS`), so a coarse grid loses no peak height.

    Parameters
    ----------
    M, C, K, F, omega
        As for :func:`stacked_response`; each member's ``omega`` increasing.

    Returns
    -------
    peak : ndarray, shape (B, n)
        ``max |X_j|`` over the member's frequency range [m].
    omega_peak : ndarray, shape (B, n)
        Where it is reached [rad/s]; ``nan`` where the largest value is at an end of the
        range (no peak inside it: an overdamped DOF whose static response is its largest).
    """
    omega = np.asarray(omega, dtype=float)
    amplitude = np.abs(stacked_response(M, C, K, F, omega))  # (B, P, n)
    B, P, n = amplitude.shape
    best = np.argmax(amplitude, axis=1)  # (B, n)
    rows = np.arange(B)[:, None]
    peak = amplitude[rows, best, np.arange(n)[None, :]]
    inside = (best > 0) & (best < P - 1)
    lo = omega[rows, np.clip(best - 1, 0, P - 1)]
    hi = omega[rows, np.clip(best + 1, 0, P - 1)]

    def height(w):  # |X_j(w_j)| of every member and DOF j at its own frequency w[:, j]
        return np.abs(np.diagonal(stacked_response(M, C, K, F, w), axis1=1, axis2=2))

    c, d = hi - _GOLD * (hi - lo), lo + _GOLD * (hi - lo)
    fc, fd = height(c), height(d)
    for _ in range(REFINE_STEPS):
        left = fc > fd  # the peak is in [lo, d]: d becomes the upper end, c the inner point
        lo, hi = np.where(left, lo, c), np.where(left, d, hi)
        kept, f_kept = np.where(left, c, d), np.where(left, fc, fd)
        new = np.where(left, hi - _GOLD * (hi - lo), lo + _GOLD * (hi - lo))
        f_new = height(new)
        c, fc = np.where(left, new, kept), np.where(left, f_new, f_kept)
        d, fd = np.where(left, kept, new), np.where(left, f_kept, f_new)
    middle = 0.5 * (lo + hi)
    refined = height(middle)
    better = inside & (refined > peak)
    peak = np.where(better, refined, peak)
    omega_peak = np.where(inside, np.where(better, middle, omega[rows, best]), np.nan)
    return peak, omega_peak


def lowest_frequencies(M, K) -> np.ndarray:
    """The lowest natural frequency [rad/s] of every member, shape (B,).

    ``sqrt`` of the smallest eigenvalue of ``L^-1 K L^-T`` with ``M = L L^T``.
    """
    M, K = np.asarray(M, dtype=float), np.asarray(K, dtype=float)
    if M.shape[-1] == 1:
        return np.sqrt(K[:, 0, 0] / M[:, 0, 0])
    L_inv = np.linalg.inv(np.linalg.cholesky(M))
    A = L_inv @ K @ np.swapaxes(L_inv, -1, -2)
    lowest = np.linalg.eigvalsh(0.5 * (A + np.swapaxes(A, -1, -2)))[:, 0]
    return np.sqrt(np.clip(lowest, 0.0, None))


def displacement_metrics(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(max |x_j|, rms x_j)`` [m] over the output times of one run, ``x`` shape
    (points, n); each of shape (n,)."""
    x = np.asarray(x, dtype=float)
    return np.max(np.abs(x), axis=0), np.sqrt(np.mean(x**2, axis=0))

"""Anti-resonances: the zeros of the undamped response, and the notches beside them."""

from __future__ import annotations

import numpy as np
import scipy.linalg

from .chain_modes import LARGE_CHAIN_DOF, chain_zeros, tridiagonal_bands
from .modes import SweepModes
from .tasks import Goal, MinimumTask, RootTask

_EPS = np.finfo(float).eps


def numerator_zeros(engine, j: int, rot: complex, lo: float, hi: float) -> list[float]:
    """Frequencies in ``[lo, hi]`` where the undamped response ``X_j`` has a zero.

    ``X_j = e_j^T adj(K - lam M) F / det(K - lam M)``, and by the Schur complement
    ``det [[K - lam M, F], [e_j^T, 0]] = -e_j^T adj(K - lam M) F``: the zeros are the finite
    real ``lam = omega^2 >= 0`` of the bordered pencil ``([[K, F], [e_j^T, 0]],
    [[M, 0], [0, 0]])`` (QZ). Roots that are natural frequencies (a mode the DOF or the load
    misses: the pole cancels) are left to the callers, which check every root on the curve.
    """
    if engine.chain_like and engine.n > LARGE_CHAIN_DOF:  # the sub-chains' natural frequencies
        bands = tridiagonal_bands(engine.system)
        zeros = chain_zeros(bands[0], bands[2], engine.force, j)
        if zeros is not None:
            return [w for w in zeros if lo * (1.0 - 1e-9) <= w <= hi * (1.0 + 1e-9)]
    n = engine.n
    f = engine.force * rot
    a = np.zeros((n + 1, n + 1), dtype=float if np.all(f.imag == 0) else complex)
    b = np.zeros((n + 1, n + 1))
    a[:n, :n], a[:n, n], a[n, j] = engine.K, f if a.dtype == complex else f.real, 1.0
    b[:n, :n] = engine.M
    alpha, beta = scipy.linalg.eig(a, b, right=False, homogeneous_eigvals=True)
    scale = max(float(np.max(np.abs(a))), float(np.max(np.abs(b))))
    finite = np.abs(beta) > 1e3 * _EPS * scale  # the singular B gives two infinite ones
    lam = alpha[finite] / beta[finite]
    real = np.abs(lam.imag) <= 1e-6 * np.abs(lam) + 1e3 * _EPS * scale
    lam = lam.real[real & (lam.real >= -1e3 * _EPS * scale)]
    omega = np.sqrt(np.maximum(lam, 0.0))
    keep = (omega >= lo * (1.0 - 1e-9)) & (omega <= hi * (1.0 + 1e-9))
    return sorted(float(w) for w in omega[keep])


#: Zeros of ``X_j`` and poles (natural frequencies) closer than this many units in the last
#: place of the largest eigenvalue ``lam_max = omega_max^2`` are at one ``omega^2``. Both
#: come from backward-stable eigensolvers (``eigh`` of ``(K, M)``, QZ of the bordered
#: pencil of :func:`numerator_zeros`), which find each semisimple eigenvalue within a
#: small multiple of ``eps * lam_max`` (Weyl's bound on the pencil scaled to entries ~ 1);
#: a zero on a pole is such a semisimple eigenvalue (its eigenvectors are ``(phi, 0)`` for
#: the mode shapes ``phi`` with ``phi_j = 0``). 512 ulps leaves room for the dimension
#: and the scaling of ``M`` while staying far below the 1e-12 (relative, in omega) at which
#: :func:`zero_brackets` already calls a zero and a pole indistinguishable. A defective
#: zero (split by ``sqrt(eps)``) is not merged: its pole then looks uncancelled and the
#: zeros beside it are dropped as indistinguishable from it (missed, never false).
ZERO_POLE_ULPS = 512


def cancel_poles(zeros: list[float], modes: SweepModes, j: int) -> tuple[list[float], list[int]]:
    """Pole-zero cancellation of ``X_j = N_j / det``, multiplicities counted.

    ``zeros`` are the real roots ``omega`` of the numerator ``N_j`` (with repetitions) and
    ``modes.omega`` the roots of ``det(K - omega^2 M)``, of multiplicity
    ``modes.multiplicity``. At each natural frequency the zeros at the same ``omega^2``
    (within :data:`ZERO_POLE_ULPS`) are counted against the poles: more zeros than poles
    leave a zero of ``X_j`` there (an antiresonance exactly at ``omega_p``; ``X_j``'s modal
    expansion has at most a simple pole, so it needs the mode not to take part,
    ``participates`` false); as many or fewer leave no zero (finite, or the pole whose
    residue is non-zero: a resonance). Returns the zeros met by no pole and the indices of
    the natural frequencies that are zeros of ``X_j``.
    """
    lam = np.asarray(zeros, dtype=float) ** 2
    lam_p = modes.omega**2
    biggest = max(modes.highest**2, float(lam.max(initial=0.0)))
    tol = ZERO_POLE_ULPS * _EPS * biggest
    # the pairs within tol, from the sorted poles (a zeros x poles table is 1.7 GB at 10^4)
    first = np.searchsorted(lam_p, lam - 2.0 * tol, side="left")
    last = np.searchsorted(lam_p, lam + 2.0 * tol, side="right")
    count = last - first
    zero = np.repeat(np.arange(lam.size), count)
    rank = np.arange(zero.size) - np.repeat(np.cumsum(count) - count, count)  # within a zero
    pole = np.repeat(first, count) + rank
    near = np.abs(lam[zero] - lam_p[pole]) <= tol
    met = np.bincount(zero[near], minlength=lam.size) > 0
    excess = np.bincount(pole[near], minlength=lam_p.size) - modes.multiplicity
    cancelled = np.flatnonzero((excess > 0) & ~modes.participates[:, j])
    return [z for z, m in zip(zeros, met) if not m], [int(g) for g in cancelled]


def _room(omega: float, others: np.ndarray) -> float:
    """Half the relative distance from ``omega`` to the nearest of ``others``, at most 1e-3."""
    others = others[others != omega]
    if others.size == 0 or omega == 0.0:
        return 1e-3
    return min(1e-3, 0.5 * float(np.min(np.abs(others - omega))) / omega)


def zero_brackets(engine, rot, candidates, natural) -> list[RootTask]:
    """Root tasks: brackets of a sign change of the real undamped ``X_j`` around each
    candidate zero, no wider than half the way to a natural frequency or another zero; a
    candidate without a sign change (a cancelled pole, rounding) is dropped."""
    brackets = []
    for j, w_z in candidates:
        others = np.array([w for d, w in candidates if d == j] + list(natural))
        delta = _room(w_z, others)
        if delta < 1e-12:
            continue  # a zero on a pole: the pole cancels, the DOF misses that mode
        brackets.append(RootTask(j, w_z * (1.0 - delta), w_z * (1.0 + delta), Goal.ZERO))
    if not brackets:
        return []
    dof = np.array([b.dof for b in brackets])
    ends = np.array([[b.lo, b.hi] for b in brackets])
    with np.errstate(all="ignore"):
        x_lo = (engine.entries(ends[:, 0], dof) * rot).real
        x_hi = (engine.entries(ends[:, 1], dof) * rot).real
    change = np.isfinite(x_lo) & np.isfinite(x_hi) & (np.sign(x_lo) * np.sign(x_hi) < 0)
    return [b for b, c in zip(brackets, change) if c]


def notch_brackets(engine, candidates, samples, barriers) -> list[MinimumTask]:
    """Minimum tasks of the damped notch beside each zero of
    the undamped response: downhill from the zero on the samples of ``|X_j|`` (the zero
    itself among them), without passing a natural frequency of ``barriers[j]`` (those whose
    pole the zeros of ``X_j`` do not cancel), to a local minimum. A zero
    whose notch damping has filled (the walk reaches a natural frequency or the end of the
    sweep) gives none: no valley without a zero, no zero without a valley."""
    if not candidates:
        return []
    dof = np.array([j for j, _ in candidates])
    where = np.array([w for _, w in candidates])
    with np.errstate(all="ignore"):
        at_zero = np.abs(engine.entries(where, dof))
    tasks = []
    for j in np.unique(dof):
        pick = np.flatnonzero((dof == j) & np.isfinite(at_zero))
        if int(j) not in samples or pick.size == 0:
            continue
        g, a, _ = samples[int(j)]
        tasks += _downhill(int(j), g, a, where[pick], at_zero[pick], barriers[int(j)])
    return tasks


def _downhill(j, g, a, w_z, a_z, natural) -> list[MinimumTask]:
    """:func:`notch_brackets` of the zeros ``w_z`` (amplitudes ``a_z``), shape (P,), of
    one DOF ``j`` on its samples ``g``, ``a``, all at once.

    With a zero inserted among the samples, the walk steps left where that is lower, else
    right, until neither is; having come from the higher side it never turns, so it ends
    where the samples stop falling in its first direction.
    """
    size = g.size
    idx = np.arange(size)
    falls_left = np.zeros(size, dtype=bool)  # a[t - 1] < a[t]: a step left goes down
    falls_left[1:] = a[:-1] < a[1:]
    falls_right = np.zeros(size, dtype=bool)  # a[t + 1] < a[t]
    falls_right[:-1] = a[1:] < a[:-1]
    stop_left = np.maximum.accumulate(np.where(falls_left, 0, idx))
    stop_right = np.minimum.accumulate(np.where(falls_right, size - 1, idx)[::-1])[::-1]
    # positions among the samples with the zero inserted at i: g[t] before it, g[t - 1] after
    i = np.searchsorted(g, w_z)
    before, after = np.maximum(i - 1, 0), np.minimum(i, size - 1)
    left = (i > 0) & (a[before] < a_z)
    right = ~left & (i < size) & (a[after] < a_z)
    end = np.where(left, stop_left[before], np.where(right, stop_right[after] + 1, i))

    def at(t, values, own):  # the samples with the zero inserted, at position t
        shifted = values[np.clip(np.where(t > i, t - 1, t), 0, size - 1)]
        return np.where(t == i, own, shifted)

    ok = (end > 0) & (end < size)
    lo_w, hi_w, at_w = at(end - 1, g, w_z), at(end + 1, g, w_z), at(end, g, w_z)
    lo_a, hi_a, at_a = at(end - 1, a, a_z), at(end + 1, a, a_z), at(end, a, a_z)
    # no natural frequency (an uncancelled pole) between the zero and the notch
    padded = np.concatenate([[-np.inf], natural, [np.inf]])
    lowest = padded[np.searchsorted(natural, w_z, side="left")]  # the last one below w_z
    highest = padded[np.searchsorted(natural, w_z, side="right") + 1]  # the first above
    ok &= (lowest < lo_w) & (hi_w < highest)
    return [
        MinimumTask(j, float(lw), float(hw), float(w), Goal.NOTCH, (float(la), float(a), float(ha)))
        for lw, hw, w, la, a, ha in zip(lo_w[ok], hi_w[ok], at_w[ok], lo_a[ok], at_a[ok], hi_a[ok])
    ]

"""The exact response of a linear system to every load but a chirp, by the matrix exponential.

Between breakpoints a load is a linear part plus harmonic terms (:class:`~springmass.loads.
Pieces`). The augmented state ``Y = [y, u, u', z_1, .., z_T]`` (force, its slope, and
``z_i = [cos, sin]`` of each term) obeys ``Y' = G Y``, so over a piece of length ``L`` one
``expm(L G)`` gives ``y(L) = Phi y + Psi1 u + Psi2 u' + sum_i Gamma_i z_i``: a first-order
hold, exact for a piecewise-linear load. An impulse ``J`` is the jump ``v += M^-1 J``.

Over one output step the free part is ``Phi = expm(h A)`` whatever breakpoints the step
holds; only its forced part ``c_j`` depends on them. So ``y_{j+1} = Phi y_j + c_j`` with one
constant ``Phi``: the forced sums ``s_j = sum_i Phi^(j-1-i) c_i`` come from a prefix scan in
``log2(N)`` rounds with ``Phi^(2^r) = expm(2^r h A)`` (no power formed by squaring), the free
part from :func:`~springmass.integrators.fixed_step.propagate` with the same powers: no
Python loop over steps.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..loads import Chirp, Load, LoadSum, Pieces
from ..system import HarmonicForce, LinearSystem, require_system
from .expm import expm
from .fixed_step import doubling_rounds, propagate

#: How far [in steps] an output time may stray from ``j * h`` and still be uniform.
UNIFORM_RTOL = 1e-6


def reference_kind(load: Load | HarmonicForce | None) -> str:
    """``"exact"`` when :func:`exact_load_trajectory` solves ``load``; ``"adaptive"`` when it
    is or holds a :class:`~springmass.loads.Chirp`, whose reference is a tight adaptive solve."""
    if isinstance(load, Chirp):
        return "adaptive"
    if isinstance(load, LoadSum) and any(reference_kind(p) == "adaptive" for p in load.loads):
        return "adaptive"
    return "exact"


def exact_load_trajectory(
    system: LinearSystem, load: Load | HarmonicForce | None, y0: ArrayLike, t: ArrayLike
) -> np.ndarray:
    """The exact states of ``M x'' + C x' + K x = load(t)`` at the output times ``t``.

    Parameters
    ----------
    system : LinearSystem
        ``n`` DOF.
    load : Load, HarmonicForce or None
        Any load with ``reference_kind(load) == "exact"``; ``None`` for free vibration.
    y0 : array_like, shape (2n, m)
        ``m`` initial states ``[x0; v0]`` [m, m/s] at ``t = 0`` as columns.
    t : array_like, shape (k,)
        Uniform output times ``t_j = j h`` [s], ``t_0 = 0``.

    Returns
    -------
    ndarray, shape (2n, k, m)
        ``[x; v]`` at each output time (state, time, trajectory). At an impulse's time the
        state is the one just after it (the right limit, as for load values); impulses
        before 0 or after ``t[-1]`` are outside the run and ignored.
    """
    require_system(system)
    n = system.n_dof
    y0 = np.asarray(y0, dtype=float)
    if y0.ndim != 2 or y0.shape[0] != 2 * n or not np.all(np.isfinite(y0)):
        raise ValueError(f"`y0` must be a finite array of shape ({2 * n}, m); got {y0.shape}")
    t, h = _uniform_times(t)
    if isinstance(load, HarmonicForce):
        load = LoadSum((load,))
    if load is not None:
        if not isinstance(load, Load):
            raise ValueError(f"`load` must be a Load or a HarmonicForce; got {type(load)}")
        if load.n_dof != n:
            raise ValueError(f"`load` has {load.n_dof} DOF but the system has {n}")
        if reference_kind(load) != "exact":
            raise ValueError("`load` holds a chirp: its reference is adaptive, not exact")
    A, B = system.state_matrices()
    start = y0.copy()
    impulses = () if load is None else load.impulses()
    for at, magnitude in impulses:
        if at == 0.0:
            start += (B @ magnitude)[:, None]
    n_steps = t.size - 1
    if n_steps == 0:
        return start[:, None, :]
    scales = h * 2.0 ** np.arange(doubling_rounds(n_steps))
    powers = expm(scales[:, None, None] * A)
    free = propagate(powers[0], start, n_steps, powers=powers)
    if load is None:
        return free
    return free + _scan(powers, _forced_steps(A, B, load, t, h))[:, :, None]


def _uniform_times(t: ArrayLike) -> tuple[np.ndarray, float]:
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size == 0 or t[0] != 0.0:
        raise ValueError(f"`t` must be a vector of output times starting at 0; got {t!r:.60}")
    h = float(t[1]) if t.size > 1 else 0.0
    j = np.arange(t.size)
    if t.size > 1 and not (
        np.isfinite(h) and h > 0 and np.all(np.abs(t - j * h) <= UNIFORM_RTOL * h)
    ):
        raise ValueError("`t` must be uniform, t_j = j h with h = t[1] > 0")
    return t, h


def _generator(A: np.ndarray, B: np.ndarray, pieces: Pieces) -> np.ndarray:
    """``G`` acting on ``[y, u, u', z_1, .., z_T]``, shape (4n + 2T, 4n + 2T) [1/s]."""
    n2, n = B.shape
    size = 2 * n2 + 2 * len(pieces.harmonics)
    G = np.zeros((size, size))
    G[:n2, :n2] = A
    G[:n2, n2 : n2 + n] = B
    G[n2 : n2 + n, n2 + n : n2 + 2 * n] = np.eye(n)
    for i, term in enumerate(pieces.harmonics):
        k = 2 * n2 + 2 * i
        G[:n2, k : k + 2] = B @ term.quadrature
        G[k, k + 1], G[k + 1, k] = -term.omega, term.omega
    return G


def _responses(E: np.ndarray, pieces: Pieces, t0: np.ndarray, L) -> np.ndarray:
    """Zero-state responses to ``pieces`` at the ends of their intervals, shape (p, 2n).

    ``E`` holds the first ``2n`` rows of ``expm(L G)``, shape (2n, D) for one length ``L``
    or (p, 2n, D) for one length per piece; ``t0`` (p,) are the pieces' starts.
    """
    n2, n = E.shape[-2], pieces.start.shape[1]
    L = np.asarray(L, dtype=float).reshape(-1, 1)
    slope = (pieces.end - pieces.start) / L
    y = _apply(E[..., n2 : n2 + n], pieces.start) + _apply(E[..., n2 + n : n2 + 2 * n], slope)
    for i, term in enumerate(pieces.harmonics):
        k = 2 * n2 + 2 * i
        on = np.flatnonzero(term.active)  # a pulse's term is on for a few steps only
        angle = term.omega * (t0[on] - term.origin)
        z = np.column_stack((np.cos(angle), np.sin(angle)))
        y[on] += _apply(E[..., k : k + 2] if E.ndim == 2 else E[on, :, k : k + 2], z)
    return y


def _apply(matrices: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    """``matrices @ vectors[i]`` for each row: one matrix (r, c) or one per row (p, r, c)."""
    if matrices.ndim == 2:
        return vectors @ matrices.T
    return np.einsum("prc,pc->pr", matrices, vectors)


def _forced_steps(A: np.ndarray, B: np.ndarray, load: Load, t: np.ndarray, h: float) -> np.ndarray:
    """``c_j``, the state at ``t_{j+1}`` driven by the load over step ``j`` from rest,
    shape (2n, N): breakpoints inside a step split it into pieces, and impulses inside it
    (or at its end) add their jumps, each carried to the step's end by ``expm(r A)``."""
    times = load.breakpoints()
    times = times[(times > 0) & (times < t[-1])]
    step = _step_of(t, h, times)
    inner = t[step] < times  # a breakpoint on an output time splits nothing
    times, step = times[inner], step[inner]
    # Every step as one piece (slices, no gather), then the split steps redone piece by piece.
    whole = load.pieces(t[:-1], t[1:])
    G = _generator(A, B, whole)
    n2 = A.shape[0]
    c = _responses(expm(h * G)[:n2], whole, t[:-1], h)
    steps = np.unique(step)
    c[steps] = 0.0

    # The pieces of the split steps: their ends sorted by (step, time).
    ends = np.concatenate((t[steps], t[steps + 1], times))
    owner = np.concatenate((steps, steps, step))
    order = np.lexsort((ends, owner))
    ends, owner = ends[order], owner[order]
    same = owner[1:] == owner[:-1]
    t0, t1, owner = ends[:-1][same], ends[1:][same], owner[:-1][same]
    kicks = [(at, B @ magnitude) for at, magnitude in load.impulses() if 0.0 < at <= t[-1]]
    kick_at = np.array([at for at, _ in kicks])
    kick_step = np.searchsorted(t, kick_at, side="left") - 1  # t_j < at <= t_{j+1}
    if t0.size == 0 and not kicks:
        return c.T
    lengths, where = np.unique(t1 - t0, return_inverse=True)
    E = expm(lengths[:, None, None] * G)[:, :n2][where]
    y = _responses(E, load.pieces(t0, t1), t0, t1 - t0)
    if kicks:
        y = np.vstack((y, [jump for _, jump in kicks]))
        owner = np.concatenate((owner, kick_step))
        t1 = np.concatenate((t1, kick_at))
    rests, where = np.unique(t[owner + 1] - t1, return_inverse=True)
    y = _apply(expm(rests[:, None, None] * A)[where], y)
    np.add.at(c, owner, y)
    return c.T


def _step_of(t: np.ndarray, h: float, times: np.ndarray) -> np.ndarray:
    """The step ``j`` with ``t_j <= time < t_{j+1}`` of each of ``times`` (inside the run):
    ``floor(time / h)`` corrected by one where rounding put it on the wrong side."""
    j = np.clip(np.floor(times / h).astype(int), 0, t.size - 2)
    j -= t[j] > times
    j += t[j + 1] <= times
    return j


def _scan(powers: np.ndarray, c: np.ndarray) -> np.ndarray:
    """``s_0 = 0``, ``s_{j+1} = Phi s_j + c_j`` for all ``j``, shape (2n, N + 1), from
    ``powers[r] = Phi^(2^r)``: after the round of span ``p`` each ``s_j`` holds the last
    ``2p`` inputs (Kogge-Stone), so ``log2(N)`` products replace the loop."""
    n2, n_steps = c.shape
    s = np.zeros((n2, n_steps + 1))
    s[:, 1:] = c
    span, r = 1, 0
    while span <= n_steps:
        s[:, span:] += powers[r] @ s[:, :-span]
        span, r = 2 * span, r + 1
    return s

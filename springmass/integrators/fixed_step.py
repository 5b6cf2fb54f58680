"""One loop for every fixed-step method, and the same method as a one-step linear map.

For a linear system under harmonic forcing, any of the step functions here is linear in the
augmented state ``Y = [x, v, cos wt, sin wt]``: ``Y_{k+1} = T Y_k`` with a constant matrix
``T`` of shape (2n + 2, 2n + 2). :func:`one_step_map` obtains ``T`` by applying the step
function itself to the columns of the identity, so the map *is* the textbook method, stage
by stage; :func:`propagate` then produces the whole trajectory ``Y_k = T^k Y_0`` with
``log2(N)`` matrix products instead of a Python loop over ``N`` steps.

Array layout: trajectories are returned as ``(2n, n_points, m)`` (state, time, trajectory).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..system import HarmonicForce, LinearSystem
from .general_load import GridImpulses, StepLoad, load_column
from .problem import LinearProblem, harmonic_force, phasor_force, rotation

StepFunction = Callable[[LinearProblem, float, np.ndarray, float], np.ndarray]


def augment(y0: np.ndarray, force: HarmonicForce | None) -> np.ndarray:
    """The state the linear maps act on: ``y0`` (free), or ``[y0; cos 0; sin 0]`` (forced)."""
    if force is None:
        return y0
    return np.vstack((y0, np.tile([[1.0], [0.0]], (1, y0.shape[1]))))


def forcing_of(force) -> Callable | None:
    """The step functions' forcing ``f(t)`` of a HarmonicForce (its quadrature form), a
    general load (:func:`~.general_load.load_column`) or ``None`` (free)."""
    if force is None:
        return None
    if isinstance(force, HarmonicForce):
        return harmonic_force(force.quadrature, force.omega)
    return load_column(force)


def integrate_loop(
    step: StepFunction,
    system: LinearSystem,
    force,
    y0: np.ndarray,
    h: float,
    n_steps: int,
    start: int = 0,
    impulses: GridImpulses | None = None,
) -> tuple[np.ndarray, int]:
    """Advance ``y0`` (shape (2n, m)) by ``n_steps`` steps of ``h``, one step at a time,
    from the time ``start * h`` (the state ``y0`` is that of step ``start``, after any
    impulse at it).

    ``force`` is a HarmonicForce, a general load (see :mod:`.general_load`) or None;
    ``impulses`` are a general load's jumps on this grid (indices counted from 0, not
    from ``start``), added to the state after the step that reaches their grid time.

    Returns
    -------
    y : ndarray, shape (2n, n_steps + 1, m)
        The states at ``t_k = (start + k) h`` (state, time, trajectory); times after a non-finite
        state are left ``nan``.
    completed : int
        Number of steps taken before the state stopped being finite (``n_steps`` on success).
    """
    forcing = forcing_of(force)
    jumps = {} if impulses is None else impulses.by_index()
    p = LinearProblem(system, forcing)
    y = np.full((y0.shape[0], n_steps + 1, y0.shape[1]), np.nan)
    y[:, 0] = y0
    state = y0
    with np.errstate(over="ignore", invalid="ignore"):
        for k in range(n_steps):
            if isinstance(forcing, StepLoad):
                forcing.start = (start + k) * h
            state = step(p, (start + k) * h, state, h)
            if start + k + 1 in jumps:
                state = state + jumps[start + k + 1]
            if not np.all(np.isfinite(state)):
                return y, k
            y[:, k + 1] = state
    return y, n_steps


def one_step_map(
    step: StepFunction, system: LinearSystem, force: HarmonicForce | None, h: float
) -> np.ndarray:
    """The matrix ``T`` with ``Y_{k+1} = T Y_k`` for ``step``.

    Free vibration: ``Y = [x, v]`` and ``T`` has shape (2n, 2n). Forced: ``Y = [x, v,
    cos(omega t), sin(omega t)]`` and ``T`` has shape (2n + 2, 2n + 2). The rows of ``x, v``
    are ``step`` applied to the columns of the identity, with the force written as
    ``[Fc, Fs] R(omega s) z`` (``s`` measured from the start of the step); the last two rows
    rotate ``z`` by ``omega h``.
    """
    n2 = 2 * system.n_dof
    if force is None:
        return step(LinearProblem(system, None), 0.0, np.eye(n2), h)
    basis = np.eye(n2 + 2)
    p = LinearProblem(system, phasor_force(force.quadrature, force.omega, basis[n2:]))
    T = np.zeros((n2 + 2, n2 + 2))
    T[:n2] = step(p, 0.0, basis[:n2], h)
    T[n2:, n2:] = rotation(force.omega * h)
    return T


def doubling_rounds(n_steps: int) -> int:
    """How many products :func:`propagate` needs for ``n_steps`` steps."""
    return max(int(n_steps).bit_length(), 1) if n_steps > 0 else 0


def propagate(
    T: np.ndarray, Y0: np.ndarray, n_steps: int, powers: np.ndarray | None = None
) -> np.ndarray:
    """All of ``Y_k = T^k Y_0`` for ``k = 0..n_steps`` by doubling.

    Parameters
    ----------
    T : ndarray, shape (d, d)
        One-step map.
    Y0 : ndarray, shape (d, m)
        Initial augmented states as columns.
    n_steps : int
        Number of steps ``N``.
    powers : ndarray, shape (doubling_rounds(n_steps), d, d), optional
        ``powers[j] = T^(2^j)``; by default formed by repeated squaring of ``T``. The exact
        solution passes ``expm(2^j h G)`` so that no power is formed by squaring.

    Returns
    -------
    ndarray, shape (d, n_steps + 1, m)
        ``Y_k`` for every ``k`` (state, time, trajectory).

    Notes
    -----
    After filling ``Y_0..Y_{p-1}``, the next block is ``Y_{p+j} = T^p Y_j``; ``p`` doubles
    each round, so ``N`` states cost ``ceil(log2(N + 1))`` products of ``T^p`` with a
    ``(d, p m)`` block, which BLAS does at full speed.
    """
    d, m = Y0.shape
    out = np.empty((d, (n_steps + 1) * m))
    out[:, :m] = Y0
    filled, j = 1, 0
    P = T
    with np.errstate(over="ignore", invalid="ignore"):
        while filled < n_steps + 1:
            if powers is not None:
                P = powers[j]
            count = min(filled, n_steps + 1 - filled)
            np.matmul(P, out[:, : count * m], out=out[:, filled * m : (filled + count) * m])
            filled += count
            j += 1
            if powers is None and filled < n_steps + 1:
                P = P @ P
    return out.reshape(d, n_steps + 1, m)

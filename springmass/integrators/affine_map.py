"""A fixed-step method under a general load, as an affine recurrence solved without a loop.

For a linear system every step function here is affine in the state and in the force values
it asks for: ``y_{j+1} = T y_j + sum_s G_s f(t_j + c_s h)``, the ``c_s h`` being the distinct
times within a step at which it evaluates the force. :func:`affine_step_map` obtains ``T``
and the ``G_s`` from the step function itself (the identity's columns with the force off,
then unit force columns at each time it asks for), so the map is the textbook method, stage
by stage. :func:`input_sequence` evaluates the load on every stage time of the run at once, and
:func:`scan_inputs` sums the forced response ``z_{j+1} = T z_j + u_j`` by doubling: ``log2 N``
vectorised passes, no Python loop over the ``N`` steps.
"""

from __future__ import annotations

import numpy as np

from ..system import LinearSystem
from .fixed_step import StepFunction
from .problem import LinearProblem


def affine_step_map(
    step: StepFunction, system: LinearSystem, h: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``T``, the force offsets ``c_s h`` and ``G = [G_1 ... G_S]`` of one step of ``h`` [s].

    Returns
    -------
    T : ndarray, shape (2n, 2n)
        The free one-step map.
    offsets : ndarray, shape (S,)
        The distinct times [s] after the start of a step at which ``step`` evaluates the
        force, increasing (rk4: ``0, h/2, h``; newmark: ``0, h``).
    G : ndarray, shape (2n, S n)
        ``G[:, s n : (s + 1) n]`` is the state's response to a unit force at ``offsets[s]``.
    """
    n, n2 = system.n_dof, 2 * system.n_dof
    asked: list[float] = []
    units: list[np.ndarray] = []  # filled after the first pass: the force at offsets[s]

    def force(t: float) -> np.ndarray:
        if not units:  # first pass: only record the times the step asks for
            asked.append(t)
            return np.zeros((n, 1))
        return units[offsets.index(t)]

    p = LinearProblem(system, force)  # one problem: an implicit step factorises once
    step(p, 0.0, np.zeros((n2, 1)), h)
    offsets = sorted(set(asked))
    # second pass on [I, 0]: the identity's columns under no force give T, then the zero
    # state under a unit force column at each offset gives G
    columns = n2 + n * len(offsets)
    for s in range(len(offsets)):
        block = np.zeros((n, columns))
        block[:, n2 + s * n : n2 + (s + 1) * n] = np.eye(n)
        units.append(block)
    out = step(p, 0.0, np.eye(n2, columns), h)
    return out[:, :n2], np.array(offsets), out[:, n2:]


def input_sequence(G: np.ndarray, offsets: np.ndarray, load, h: float, n_steps: int) -> np.ndarray:
    """``u_j = sum_s G_s f(t_j + c_s h)`` for ``j = 0..n_steps - 1``, shape (2n, n_steps).

    The times are formed as the step loop forms them (``j h``, then ``+ c_s h``), so both
    engines evaluate the load at the same floating-point times: one vectorised call per
    offset, which keeps one (N, n) block of force values in memory at a time.
    """
    n = G.shape[1] // offsets.size
    t = np.arange(n_steps) * h
    U = np.zeros((G.shape[0], n_steps))
    before = getattr(load, "left_limit", load)
    for s, offset in enumerate(offsets):  # at most 3 offsets (rk4: 0, h/2, h)
        # after a jump at the step's start, before one later (as the loop's StepLoad)
        values = load(t + offset) if offset <= 0 else before(t + offset)
        F = np.asarray(values, dtype=float).reshape(n_steps, n)
        U += G[:, s * n : (s + 1) * n] @ F.T
    return U


def scan_inputs(T: np.ndarray, U: np.ndarray) -> np.ndarray:
    """The forced response ``z_0 = 0``, ``z_{j+1} = T z_j + u_j``, shape (d, N + 1).

    Parameters
    ----------
    T : ndarray, shape (d, d)
        One-step map.
    U : ndarray, shape (d, N)
        Inputs ``u_j``.

    Notes
    -----
    After the round of width ``w``, ``z_k`` holds ``sum_{i = k - w}^{k - 1} T^(k-1-i) u_i``,
    the last ``w`` inputs; the next round adds ``T^w z_{k - w}``, which doubles the window
    (a Hillis-Steele scan of the affine maps). ``ceil(log2 N)`` rounds of one ``(d, d)``
    by ``(d, N)`` product each.
    """
    d, N = U.shape
    Z = np.zeros((d, N + 1))
    Z[:, 1:] = U
    P, width = T, 1
    with np.errstate(over="ignore", invalid="ignore"):
        while width < N:
            Z[:, width + 1 :] += P @ Z[:, 1 : N + 1 - width]  # z_0 = 0 adds nothing
            width *= 2
            if width < N:
                P = P @ P
    return Z

"""Frequency response of a sparse model by one sparse LU per frequency.

``(K - omega^2 M + i omega C) X = F`` is factored by SuperLU at every frequency and ``X``
kept at the output DOFs only: memory is that of one factor plus ``frequencies x outputs``.
The cost is one sparse factorisation per frequency, so :data:`MAX_DIRECT_WORK` bounds
``n x frequencies`` before any work starts; mode superposition
(:mod:`.modal_superposition`) is the method for large models and many frequencies.

Pure core: numpy/scipy only.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike
from scipy.sparse.linalg import splu

from ..sparse_system import SparseSystem

#: Most ``DOF x frequencies`` of a direct sparse sweep (a 300-DOF beam at 1,000 points is
#: 3e5; a 10,000-DOF lattice at 1,000 points, 1e7, takes minutes).
MAX_DIRECT_WORK = 20_000_000


def sweep_inputs(force: ArrayLike, omega: ArrayLike, n: int) -> tuple[np.ndarray, np.ndarray]:
    """``(F (n,), omega (p,))`` checked: a finite force of ``n`` entries (real or complex)
    and finite frequencies >= 0 [rad/s]."""
    F = np.atleast_1d(np.asarray(force))
    if F.shape != (n,) or not np.all(np.isfinite(F)):
        raise ValueError(f"`force` must be a finite vector of shape ({n},); got shape {F.shape}")
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    if w.ndim != 1 or w.size == 0 or not np.all(np.isfinite(w)) or np.any(w < 0):
        raise ValueError("`omega` must be a non-empty vector of finite frequencies >= 0")
    return F, w


def output_dofs(dofs: ArrayLike | None, n: int) -> np.ndarray:
    """``dofs`` (from 0) as a vector of distinct ints in ``[0, n)``; ``None`` is every DOF."""
    if dofs is None:
        return np.arange(n)
    d = np.atleast_1d(np.asarray(dofs))
    if d.ndim != 1 or d.size == 0 or not np.issubdtype(d.dtype, np.integer):
        raise ValueError("`dofs` must be a non-empty vector of DOF numbers (from 0)")
    if np.any(d < 0) or np.any(d >= n) or np.unique(d).size != d.size:
        raise ValueError(f"`dofs` must be distinct DOF numbers from 0 to {n - 1}; got {d}")
    return d


def direct_sweep(
    system: SparseSystem, force: ArrayLike, omega: ArrayLike, dofs: ArrayLike | None = None
):
    """The response to ``force`` (n,) [N] over ``omega`` (p,) [rad/s] at ``dofs`` (default
    every DOF) by one sparse LU per frequency: a
    :class:`~springmass.results.modal_sweep.ModalSweep` with ``method="direct"``.

    ``ValueError`` naming the parameter as :func:`sweep_inputs` and :func:`output_dofs`, and
    when ``n x p`` exceeds :data:`MAX_DIRECT_WORK`.
    """
    from ..results.modal_sweep import ModalSweep

    n = system.n_dof
    F, w = sweep_inputs(force, omega, n)
    d = output_dofs(dofs, n)
    if n * w.size > MAX_DIRECT_WORK:
        raise ValueError(
            f"a direct sweep of {n:,} DOF x {w.size:,} frequencies is {n * w.size:,} DOF-"
            f"frequencies, more than the limit of {MAX_DIRECT_WORK:,} (one sparse LU per "
            "frequency); use the modal method"
        )
    M, C, K = system.M, system.C, system.K
    response = np.empty((w.size, d.size), dtype=complex)
    rhs = F.astype(complex)
    for j, wj in enumerate(w):
        Z = sp.csc_matrix(K - wj * wj * M + 1j * wj * C)
        try:
            x = splu(Z, permc_spec="MMD_AT_PLUS_A").solve(rhs)
        except RuntimeError:  # exactly singular: an undamped natural frequency on the grid
            x = np.full(n, np.inf + 0j)
        response[j] = x[d]
    return ModalSweep(omega=w, dofs=d, response=response, method="direct")

"""A generated finite-element-like model: a long beam as a 3-D lattice of masses and springs.

``nx x ny x nz`` point masses on a regular grid (``x`` along the beam), each joined to its
grid neighbours by axial springs, one displacement DOF per mass (a scalar lattice: the
model of a bar's longitudinal or a membrane's transverse motion, with the sparsity of a
3-D finite-element mesh). The ``x = 0`` face is tied to the wall by springs of the same
stiffness, so ``K`` is positive definite. DOF ``i`` is the mass at
``(ix, iy, iz)`` with ``i = (ix * ny + iy) * nz + iz``.

It exists to measure and test the sparse paths on a model of any size without shipping
files (``bench/bench_fe_model.py``, ``bench/make_fe_model.py``). Pure core: numpy/scipy.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


def lattice_beam(
    nx: int, ny: int, nz: int, mass: float = 1.0, stiffness: float = 1.0e4
) -> tuple[sp.csc_matrix, sp.csc_matrix]:
    """``(M, K)`` of the lattice, each ``n x n`` CSC with ``n = nx ny nz``.

    Parameters
    ----------
    nx, ny, nz : int
        Masses along the beam and across it, each >= 1.
    mass : float
        Each point mass [kg]; ``M = mass I``.
    stiffness : float
        Each spring [N/m].
    """
    for name, v in (("nx", nx), ("ny", ny), ("nz", nz)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
            raise ValueError(f"`{name}` must be a whole number >= 1; got {v!r}")
    if not (np.isfinite(mass) and mass > 0 and np.isfinite(stiffness) and stiffness > 0):
        raise ValueError("`mass` and `stiffness` must be finite numbers > 0")
    n = nx * ny * nz
    index = np.arange(n).reshape(nx, ny, nz)
    first = [index[:-1].ravel(), index[:, :-1].ravel(), index[:, :, :-1].ravel()]
    second = [index[1:].ravel(), index[:, 1:].ravel(), index[:, :, 1:].ravel()]
    i, j = np.concatenate(first), np.concatenate(second)
    links = sp.coo_matrix((np.full(i.size, stiffness), (i, j)), shape=(n, n))
    links = (links + links.T).tocsc()
    degree = np.asarray(links.sum(axis=1)).ravel()
    degree[index[0].ravel()] += stiffness  # the wall springs of the x = 0 face
    K = (sp.diags(degree) - links).tocsc()
    K.sort_indices()
    M = sp.diags(np.full(n, float(mass))).tocsc()
    return M, K

"""Sparse linear systems ``M x'' + C x' + K x = f(t)``: finite-element models that stay sparse.

:class:`SparseSystem` is the sparse sibling of :class:`~springmass.system.LinearSystem`: the
same rules (``M`` symmetric positive definite, ``C`` and ``K`` symmetric positive
semi-definite, square, finite, one size), checked without ever forming a dense matrix.

* Symmetry: ``max|A - A^T| <= SYMMETRY_RTOL max|A|`` on the stored entries.
* Definiteness, by Sylvester's law of inertia: the pivots of ``A = L D L^T`` have the signs
  of ``A``'s eigenvalues. SuperLU with ``SymmetricMode`` and ``diag_pivot_thresh = 0``
  pivots on the diagonal only (a fill-reducing symmetric permutation), so the diagonal of
  its ``U`` is ``D``: ``M`` is positive definite when every pivot is > 0. No tolerance is
  involved (``diag(1, 1e99)`` passes), the factor is what an eigensolver needs anyway, and
  it costs one sparse factorisation, where an ``eigsh`` of the smallest eigenvalue would
  take many solves and a tolerance. Should SuperLU leave the diagonal (a zero diagonal
  entry), the matrix is refused as not positive definite, which it then is not
  (a positive definite matrix has a positive diagonal).
* ``K`` and ``C`` are semi-definite when ``A + tau I`` is positive definite with
  ``tau = SYMMETRY_RTOL * max|A| * n``, the tolerance of the dense check.

Pure core: numpy/scipy only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from .system import SYMMETRY_RTOL, LinearSystem, collect_problems

#: Most DOF of a sparse model (a 3-D lattice of 10^6 DOF factors in minutes and GB).
MAX_SPARSE_DOF = 1_000_000
#: Most stored entries of one sparse matrix (8 + 4 bytes each, plus the factor's fill).
MAX_SPARSE_NNZ = 20_000_000


def as_sparse(name: str, value) -> sp.csc_matrix:
    """``value`` (a sparse matrix or an array) as a finite square float CSC matrix with
    ``ValueError`` naming ``name`` otherwise."""
    try:
        a = sp.csc_matrix(value, dtype=float) if sp.issparse(value) else None
    except (TypeError, ValueError):
        a = None
    if a is None:
        dense = np.asarray(value)
        if dense.ndim == 0:
            dense = dense.reshape(1, 1)
        if dense.ndim != 2 or not np.issubdtype(dense.dtype, np.number):
            raise ValueError(f"`{name}` must be a square matrix of real numbers")
        if np.iscomplexobj(dense):
            raise ValueError(f"`{name}` must hold real numbers, not complex ones")
        a = sp.csc_matrix(dense.astype(float))
    if a.shape[0] != a.shape[1]:
        raise ValueError(f"`{name}` must be a square matrix; got shape {a.shape}")
    if a.shape[0] == 0:
        raise ValueError(f"`{name}` must have at least one row")
    a.sum_duplicates()
    if not np.all(np.isfinite(a.data)):
        raise ValueError(f"`{name}` must contain only finite numbers")
    return a


def symmetric_factor(A: sp.spmatrix):
    """SuperLU's ``L D L^T`` of the symmetric ``A`` (diagonal pivots only), or ``None`` when
    it had to leave the diagonal (or met a zero pivot); see the module docstring."""
    try:
        lu = splu(
            sp.csc_matrix(A),
            permc_spec="MMD_AT_PLUS_A",
            diag_pivot_thresh=0.0,
            options={"SymmetricMode": True},
        )
    except RuntimeError:  # "Factor is exactly singular"
        return None
    if not np.array_equal(lu.perm_r, lu.perm_c):
        return None
    return lu


def positive_pivots(lu) -> bool:
    """Whether every pivot of a :func:`symmetric_factor` is > 0 (positive definite)."""
    return lu is not None and bool(np.all(lu.U.diagonal() > 0))


def check_sparse_definite(name: str, a: sp.csc_matrix, positive: bool) -> None:
    """``ValueError`` naming ``name`` unless ``a`` is symmetric and positive definite
    (``positive``) or semi-definite; never densifies ``a``."""
    scale = max(float(np.max(np.abs(a.data), initial=0.0)), np.finfo(float).tiny)
    diff = (a - a.T).tocsc()
    asym = float(np.max(np.abs(diff.data), initial=0.0))
    if asym > SYMMETRY_RTOL * scale:
        raise ValueError(
            f"`{name}` must be symmetric; largest |a_ij - a_ji| is {asym:.3g} "
            f"(relative {asym / scale:.3g})"
        )
    sym = (0.5 * (a + a.T)).tocsc()
    if positive:
        if not positive_pivots(symmetric_factor(sym)):
            raise ValueError(
                f"`{name}` must be positive definite; its L D L^T factorisation has a pivot <= 0"
            )
        return
    if a.nnz == 0:
        return
    tau = SYMMETRY_RTOL * scale * a.shape[0]
    if not positive_pivots(symmetric_factor(sym + tau * sp.identity(a.shape[0], format="csc"))):
        raise ValueError(
            f"`{name}` must be positive semi-definite; it has an eigenvalue below "
            f"-{tau:.3g} (a pivot <= 0 of its L D L^T factorisation, shifted by that much)"
        )


def sparse_problems(M, C, K) -> list[str]:
    """Every rule ``M``, ``C``, ``K`` break, one message each beginning with the matrix's name
    (as :func:`springmass.system.matrix_problems`, for sparse matrices)."""
    return collect_problems(M, C, K, as_sparse, check_sparse_definite)


@dataclass(frozen=True, eq=False)
class SparseSystem:
    """``M x'' + C x' + K x = f(t)`` with sparse ``M`` [kg], ``C`` [N s/m], ``K`` [N/m].

    Parameters
    ----------
    M, C, K : sparse matrix or array_like, shape (n, n)
        As for :class:`~springmass.system.LinearSystem`; ``C=None`` is no damping. Stored
        as symmetrised CSC matrices (``(A + A^T) / 2``).

    Raises
    ------
    ValueError
        Naming the offending matrix and the rule it breaks (all of them, ``; ``-joined).
    """

    M: sp.csc_matrix
    C: sp.csc_matrix | None
    K: sp.csc_matrix

    def __post_init__(self):
        C = self.C
        if C is None:  # no damping: a zero matrix of M's size (M's own errors come below)
            try:
                n = as_sparse("M", self.M).shape[0]
            except ValueError:
                n = 1
            C = sp.csc_matrix((n, n))
        for name, a in (("M", self.M), ("K", self.K), ("C", C)):
            if sp.issparse(a) and a.nnz > MAX_SPARSE_NNZ:
                raise ValueError(
                    f"`{name}` has {a.nnz:,} stored entries, more than the limit of "
                    f"{MAX_SPARSE_NNZ:,}"
                )
            if hasattr(a, "shape") and len(a.shape) == 2 and a.shape[0] > MAX_SPARSE_DOF:
                raise ValueError(
                    f"`{name}` is {a.shape[0]:,}x{a.shape[1]:,}, more than the limit of "
                    f"{MAX_SPARSE_DOF:,} DOF"
                )
        problems = sparse_problems(self.M, C, self.K)
        if problems:
            raise ValueError("; ".join(problems))
        for name, a in (("M", self.M), ("C", C), ("K", self.K)):
            a = as_sparse(name, a)
            object.__setattr__(self, name, (0.5 * (a + a.T)).tocsc())

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom ``n``."""
        return self.M.shape[0]

    @property
    def damped(self) -> bool:
        """Whether ``C`` holds any non-zero entry."""
        return bool(np.any(self.C.data != 0))

    def dense(self) -> LinearSystem:
        """The same system as a dense :class:`LinearSystem` (``n^2`` memory: small models)."""
        return LinearSystem(self.M.toarray(), self.C.toarray(), self.K.toarray())

"""SparseSystem: the dense rules, checked without densifying."""

import numpy as np
import pytest
import scipy.sparse as sp

from springmass.sparse_system import SparseSystem, positive_pivots, symmetric_factor
from springmass.system import LinearSystem


def chain(n: int = 8) -> LinearSystem:
    return LinearSystem.chain(np.linspace(1, 2, n), np.linspace(100, 200, n + 1))


def test_symmetric_factor_counts_the_inertia():
    """SuperLU's diagonal pivots have the signs of the eigenvalues (Sylvester)."""
    rng = np.random.default_rng(3)
    A = rng.standard_normal((40, 40))
    A = A + A.T
    lu = symmetric_factor(sp.csc_matrix(A))
    assert lu is not None
    assert np.sum(lu.U.diagonal() < 0) == np.sum(np.linalg.eigvalsh(A) < 0)
    assert not positive_pivots(lu)
    assert positive_pivots(symmetric_factor(sp.csc_matrix(A @ A.T + np.eye(40))))


def test_accepts_a_chain_and_keeps_it_sparse():
    d = chain()
    s = SparseSystem(sp.csc_matrix(d.M), sp.csc_matrix(d.C), sp.csc_matrix(d.K))
    assert sp.issparse(s.K) and s.n_dof == 8 and not s.damped
    np.testing.assert_array_equal(s.dense().K, d.K)
    assert SparseSystem(sp.identity(3), None, sp.identity(3)).C.nnz == 0


def test_diag_wide_range_is_positive_definite():
    SparseSystem(sp.diags([1.0, 1e99]), None, sp.diags([0.0, 1.0]))


@pytest.mark.parametrize(
    "M, C, K, match",
    [
        (sp.diags([1.0, -1.0]), None, sp.identity(2), "`M` must be positive definite"),
        (sp.identity(2), None, sp.csc_matrix([[1.0, 2.0], [0.0, 1.0]]), "`K` must be symmetric"),
        (
            sp.identity(2),
            None,
            sp.csc_matrix([[1.0, 2.0], [2.0, 1.0]]),
            "`K` must be positive semi",
        ),
        (sp.identity(2), None, sp.identity(3), "must have the same size"),
        (sp.identity(2), None, sp.csc_matrix((2, 3)), "`K` must be a square matrix"),
        (sp.identity(2), None, sp.diags([1.0, np.nan]), "`K` must contain only finite"),
        (sp.diags([1.0, 0.0]), None, sp.identity(2), "`M` must be positive definite"),
    ],
)
def test_refuses_what_the_dense_system_refuses(M, C, K, match):
    with pytest.raises(ValueError, match=match):
        SparseSystem(M, C, K)


def test_size_limits_come_before_any_check(monkeypatch):
    import springmass.sparse_system as ss

    monkeypatch.setattr(ss, "MAX_SPARSE_DOF", 4)
    with pytest.raises(ValueError, match=r"`M` is 5x5, more than the limit of 4 DOF"):
        SparseSystem(sp.identity(5), None, sp.identity(5))
    monkeypatch.setattr(ss, "MAX_SPARSE_NNZ", 2)
    with pytest.raises(ValueError, match=r"`M` has 3 stored entries, more than the limit of 2"):
        SparseSystem(sp.identity(3, format="csc"), None, sp.identity(3, format="csc"))

"""The lowest modes by shift-invert ARPACK against dense eigh / the state-space eigenvalues."""

import numpy as np
import pytest
import scipy.sparse as sp

from springmass.modal import modal_analysis
from springmass.sparse_modal import lowest_modes
from springmass.sparse_system import SparseSystem
from springmass.system import LinearSystem


def model(n: int, extra_damper: float = 0.0, free: bool = False):
    rng = np.random.default_rng(1)
    springs = rng.uniform(100, 200, n + 1)
    if free:
        springs = springs[1:n]  # n - 1 links, no wall: one rigid-body mode
        K = np.zeros((n, n))
        i = np.arange(n - 1)
        K[i, i] += springs
        K[i + 1, i + 1] += springs
        K[i, i + 1] -= springs
        K[i + 1, i] -= springs
    else:
        K = LinearSystem.chain(np.ones(n), springs).K
    M = np.diag(rng.uniform(1, 2, n))
    C = 0.01 * K + 0.02 * M
    C[0, 0] += extra_damper  # a discrete damper at DOF 1: not proportional
    return LinearSystem(M, C, K)


def as_sparse(d: LinearSystem) -> SparseSystem:
    return SparseSystem(sp.csc_matrix(d.M), sp.csc_matrix(d.C), sp.csc_matrix(d.K))


@pytest.mark.parametrize("extra, free", [(0.0, False), (5.0, False), (0.0, True)])
def test_lowest_modes_equal_dense_eigh(extra, free):
    dense = model(150, extra, free)
    k = 12
    got, want = lowest_modes(as_sparse(dense), k), modal_analysis(dense)
    w = want.natural_frequencies[:k]
    scale = float(want.natural_frequencies[-1])
    np.testing.assert_allclose(got.natural_frequencies, w, rtol=1e-8, atol=1e-8 * scale)
    np.testing.assert_allclose(got.mode_shapes, want.mode_shapes[:, :k], atol=1e-8)
    np.testing.assert_allclose(got.eigenvalues, want.eigenvalues[:k], rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(got.damping_ratios, want.damping_ratios[:k], rtol=1e-8)
    assert got.proportional == want.proportional == (extra == 0.0)
    assert got.regimes == want.regimes[:k]


def test_consistent_mass_matrix():
    """A non-diagonal (consistent) mass matrix takes the generalized shift-invert path."""
    dense = model(80)
    n = 80
    M = dense.M + 0.1 * (np.eye(n, k=1) + np.eye(n, k=-1))
    d = LinearSystem(M, dense.C, dense.K)
    got, want = lowest_modes(as_sparse(d), 8), modal_analysis(d)
    w = want.natural_frequencies[:8]
    np.testing.assert_allclose(got.natural_frequencies, w, rtol=1e-10)
    np.testing.assert_allclose(got.mode_shapes, want.mode_shapes[:, :8], atol=1e-8)


def test_a_dense_system_is_accepted_and_all_modes_fall_back_to_dense():
    dense = model(6, 5.0)
    got, want = lowest_modes(dense, 6), modal_analysis(dense)
    np.testing.assert_allclose(got.eigenvalues, want.eigenvalues, rtol=1e-12)


@pytest.mark.parametrize("k, match", [(0, "whole number >= 1"), (7, "at most 6"), (2.0, "whole")])
def test_mode_count_is_checked(k, match):
    with pytest.raises(ValueError, match=match):
        lowest_modes(model(6), k)


def test_mode_limit(monkeypatch):
    import springmass.sparse_modal as sm

    monkeypatch.setattr(sm, "MAX_SPARSE_MODES", 3)
    with pytest.raises(ValueError, match=r"at most 3 \(the system's 6 DOF and the limit of 3"):
        lowest_modes(model(6), 4)

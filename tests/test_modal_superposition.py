"""Modal and direct sparse sweeps against each other and the dense sweep."""

import numpy as np
import pytest
import scipy.sparse as sp

from springmass.frequency import sweep as dense_sweep
from springmass.frequency.modal_superposition import modal_sweep
from springmass.frequency.sparse_direct import direct_sweep
from springmass.modal_basis import modal_basis
from springmass.sparse_system import SparseSystem
from springmass.system import LinearSystem


def model(n: int, extra: float) -> LinearSystem:
    rng = np.random.default_rng(2)
    K = LinearSystem.chain(np.ones(n), rng.uniform(100, 200, n + 1)).K
    M = np.diag(rng.uniform(1, 2, n))
    C = 0.01 * K + 0.02 * M
    C[n // 2, n // 2] += extra
    return LinearSystem(M, C, K)


def sparse(d):
    return SparseSystem(sp.csc_matrix(d.M), sp.csc_matrix(d.C), sp.csc_matrix(d.K))


@pytest.mark.parametrize("extra", [0.0, 3.0])
def test_modal_sweep_with_all_modes_equals_direct(extra):
    d = model(40, extra)
    s = sparse(d)
    F = np.random.default_rng(0).standard_normal(40)
    w = np.linspace(0.0, 40.0, 300)
    modal = modal_sweep(modal_basis(s, 40), F, w, dofs=[0, 7, 39])
    direct = direct_sweep(s, F, w, dofs=[0, 7, 39])
    scale = np.max(np.abs(direct.response))
    np.testing.assert_allclose(modal.response, direct.response, rtol=0, atol=1e-10 * scale)
    assert modal.static_captured == pytest.approx(1.0, abs=1e-10)
    assert modal.static_residual < 1e-10
    full = dense_sweep(d, F, w).response[:, [0, 7, 39]]
    np.testing.assert_allclose(direct.response, full, rtol=0, atol=1e-10 * scale)


def test_truncation_is_stated_and_shrinks_with_more_modes():
    s = sparse(model(60, 0.0))
    F = np.zeros(60)
    F[5] = 1.0
    w = np.linspace(0.1, 5.0, 50)
    few, more = (modal_sweep(modal_basis(s, k), F, w, [5]) for k in (4, 30))
    assert 0 < few.static_captured < more.static_captured <= 1 + 1e-12
    assert more.static_residual < few.static_residual
    t = few.truncation()
    assert t["modes"] == 4 and t["method"] == "modal"
    assert t["highest_mode_frequency"] == pytest.approx(float(few.highest_mode))


def test_limits_are_enforced_before_work():
    s = sparse(model(10, 0.0))
    with pytest.raises(ValueError, match="more than the limit of"):
        direct_sweep(s, np.ones(10), np.linspace(0, 1, 3_000_000))
    with pytest.raises(ValueError, match="`dofs` must be distinct DOF numbers from 0 to 9"):
        direct_sweep(s, np.ones(10), [1.0], dofs=[10])
    with pytest.raises(ValueError, match="`force` must be a finite vector of shape \\(10,\\)"):
        modal_sweep(modal_basis(s, 3), np.ones(9), [1.0])

"""Sparse sweeps at output DOFs (frequency/sparse_sweep.py) against the dense engine."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from springmass.frequency import sweep
from springmass.frequency.sparse_sweep import sparse_sweep
from springmass.modal import modal_analysis
from springmass.modal_basis import modal_basis
from springmass.results import FrequencySweep
from springmass.sparse_system import SparseSystem
from springmass.system import LinearSystem

N = 30


def damped_chain() -> tuple[LinearSystem, SparseSystem, np.ndarray]:
    chain = LinearSystem.chain(np.ones(N), np.full(N, 1000.0), None)
    C = 0.2 * chain.M + 1e-4 * chain.K  # Rayleigh: proportional
    dense = LinearSystem(chain.M, C, chain.K)
    sparse = SparseSystem(sp.csc_matrix(chain.M), sp.csc_matrix(C), sp.csc_matrix(chain.K))
    F = np.zeros(N)
    F[-1] = 1.0
    return dense, sparse, F


@pytest.mark.parametrize("method", ["direct", "modal"])
def test_every_mode_or_direct_equals_the_dense_engine(method):
    """With every mode kept the superposition is the direct solve rearranged: response,
    refined resonances (frequency, amplitude, Q) and one resonance per mode all agree."""
    dense, sparse, F = damped_chain()
    omega = np.linspace(0.5, 20.0, 400)
    ref = sweep(dense, F, omega, dofs=[1, N])
    basis = modal_basis(sparse, N) if method == "modal" else None
    modes = basis.modes if basis is not None else modal_analysis(dense)
    got = sparse_sweep(sparse, F, omega, ref.reference, modes, np.array([0, N - 1]), basis)
    scale = float(np.max(np.abs(ref.response)))
    np.testing.assert_allclose(
        got.response, ref.response[:, [0, N - 1]], rtol=0, atol=1e-11 * scale
    )
    assert got.columns == got.dofs == (1, N)
    assert len(got.resonances) == len(ref.resonances) == 12
    for a, b in zip(got.resonances, ref.resonances):
        assert a.dof == b.dof
        assert a.omega == pytest.approx(b.omega, rel=1e-8)  # sqrt(eps) x bandwidth
        assert a.amplitude == pytest.approx(b.amplitude, rel=1e-12)
        assert a.q == pytest.approx(b.q, rel=1e-8)
    assert len(got.mode_resonances) == len(ref.mode_resonances) == N
    for a, b in zip(got.mode_resonances, ref.mode_resonances):
        assert (a.mode, a.dof) == (b.mode, b.dof)
        assert a.omega == pytest.approx(b.omega, rel=1e-12)
        assert a.q == pytest.approx(b.q, rel=1e-10)
    truncation = got.truncation
    assert truncation["method"] == method
    if method == "modal":
        assert truncation["modes"] == N
        assert truncation["static_compliance_captured"] == pytest.approx(1.0, abs=1e-12)


def test_truncated_modes_state_their_static_error():
    """Five of 30 modes: the stated static residual at the tip is the modal sweep's actual
    relative error at omega = 0 against the direct (exact) solve."""
    _, sparse, F = damped_chain()
    omega = np.array([0.0, 0.5, 1.0])
    basis = modal_basis(sparse, 5)
    tip = np.array([N - 1])
    modal = sparse_sweep(sparse, F, omega, 1.0, basis.modes, tip, basis)
    direct = sparse_sweep(sparse, F, omega, 1.0, basis.modes, tip)
    error = abs(modal.response[0, 0] - direct.response[0, 0]) / abs(direct.response[0, 0])
    # stated at omega^2 = sigma, the eigensolver's shift just below 0: not quite omega = 0
    assert modal.truncation["static_residual"] == pytest.approx(error, rel=1e-6)
    assert 0 < modal.truncation["static_compliance_captured"] < 1


def test_columns_must_hold_the_dofs():
    w = np.array([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"`dofs` must be .* among the response's columns"):
        FrequencySweep(w, w, 1.0, np.ones((3, 2)), columns=(4, 9), dofs=(5,))
    with pytest.raises(ValueError, match=r"`columns` must be 2 ascending distinct DOF"):
        FrequencySweep(w, w, 1.0, np.ones((3, 2)), columns=(9, 4))
    sw = FrequencySweep(w, w, 1.0, np.ones((3, 2)), columns=(4, 9), dofs=(9,))
    assert list(sw.dof_columns) == [1] and sw.column(4) == 0


def test_direct_refines_as_many_peaks_as_its_grid_pays_for():
    """100 frequencies pay for 4 refined peaks (one sparse LU per evaluation): the 4
    highest have Q, the rest keep their grid values, and the summary counts both."""
    dense, sparse, F = damped_chain()
    omega = np.linspace(0.5, 20.0, 100)
    got = sparse_sweep(sparse, F, omega, 1.0, modal_analysis(dense), np.array([0, N - 1]))
    refined = [r for r in got.resonances if r.q is not None]
    assert got.truncation["peaks_refined"] == len(refined) == 4
    assert got.truncation["peaks_on_grid"] == len(got.resonances) > 4
    grid = [r for r in got.resonances if r.q is None]
    assert all(r.omega in omega for r in grid)
    lowest = min(r.amplitude for r in refined)
    assert all(r.amplitude <= lowest for r in grid)  # the highest were refined

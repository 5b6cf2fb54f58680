"""Modal time simulation with every mode against the exact reference of the full system."""

import numpy as np
import pytest
import scipy.sparse as sp

from springmass.integrators.exact_loads import exact_load_trajectory
from springmass.loads import Chirp, Impulse, Step
from springmass.modal_basis import modal_basis
from springmass.modal_simulation import modal_simulation
from springmass.sparse_system import SparseSystem
from springmass.system import HarmonicForce, LinearSystem

N = 10


def systems(extra: float):
    d = LinearSystem.chain(
        np.linspace(1, 2, N), np.linspace(100, 200, N + 1), np.linspace(0.1, 0.5, N + 1)
    )
    C = d.C.copy()
    C[0, 0] += extra
    d = LinearSystem(d.M, C, d.K)
    return d, SparseSystem(sp.csc_matrix(d.M), sp.csc_matrix(d.C), sp.csc_matrix(d.K))


rng = np.random.default_rng(0)
LOADS = [
    None,
    HarmonicForce(rng.standard_normal(N), 7.0, 0.3),
    Step(rng.standard_normal(N), 0.333),
    Impulse(rng.standard_normal(N), 0.5),
]


@pytest.mark.parametrize("extra", [0.0, 2.0])
@pytest.mark.parametrize("load", LOADS, ids=["free", "harmonic", "step", "impulse"])
def test_all_modes_equal_the_exact_reference(load, extra):
    dense, sparse = systems(extra)
    x0, v0 = rng.standard_normal((2, N)), rng.standard_normal((2, N))
    t = np.arange(300) * 0.01
    x, v = modal_simulation(modal_basis(sparse, N), load, x0, v0, t)
    y = exact_load_trajectory(dense, load, np.vstack((x0.T, v0.T)), t)
    np.testing.assert_allclose(x, np.transpose(y[:N], (2, 1, 0)), rtol=0, atol=1e-11)
    np.testing.assert_allclose(v, np.transpose(y[N:], (2, 1, 0)), rtol=0, atol=1e-10)


def test_output_dofs_and_refusals():
    _, sparse = systems(0.0)
    basis = modal_basis(sparse, 3)
    t = np.arange(5) * 0.1
    x, v = modal_simulation(basis, None, np.ones((1, N)), np.zeros((1, N)), t, dofs=[2, 4])
    assert x.shape == v.shape == (1, 5, 2)
    with pytest.raises(ValueError, match="chirp"):
        modal_simulation(
            basis, Chirp(np.ones(N), 1.0, 2.0, 1.0), np.zeros((1, N)), np.zeros((1, N)), t
        )
    with pytest.raises(ValueError, match=r"`x0` must be a finite array of shape \(m, 10\)"):
        modal_simulation(basis, None, np.zeros((1, 3)), np.zeros((1, 3)), t)


def test_a_load_projected_in_chunks_is_the_same(monkeypatch):
    """The load's pieces are projected a few intervals at a time: same numbers."""
    import springmass.modal_simulation as ms
    from springmass.loads import LoadSum

    _, sparse = systems(0.0)
    basis = modal_basis(sparse, 6)
    load = LoadSum((LOADS[1], LOADS[2]))
    x0 = np.zeros((1, N))
    t = np.arange(50) * 0.02
    whole = modal_simulation(basis, load, x0, x0, t)
    monkeypatch.setattr(ms, "PIECE_VALUES", 3 * N)  # 3 intervals per chunk
    np.testing.assert_array_equal(modal_simulation(basis, load, x0, x0, t)[0], whole[0])

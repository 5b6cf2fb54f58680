"""Tridiagonal solves (springmass.frequency.tridiagonal) and the chain paths that use them:
the stacked LAPACK call against one call per frequency (to the bit), chains solved from
their bands against dense LU, and a large chain without an ``n x n`` array."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest

from springmass.frequency import frequency_response, sweep, tridiagonal
from springmass.frequency.finders import REFINE_RTOL
from springmass.frequency.modes import sweep_modes
from springmass.frequency.stiffness import DynamicStiffness
from springmass.system import LinearSystem


def _chain(n, damping, seed=0, proportional=False):
    """Random masses and springs; dampers proportional to the springs or not."""
    rng = np.random.default_rng(seed)
    springs = rng.uniform(50.0, 150.0, n + 1)
    dampers = damping * (springs if proportional else rng.uniform(0.0, 150.0, n + 1))
    return LinearSystem.chain(rng.uniform(0.5, 2.0, n), springs, dampers)


def _diagonals(system):
    M, C, K = system.bands
    off = (K.off, M.off, C.off)
    return off, (K.main, M.main, C.main), off


def _bits(x):
    return x.view(float), np.signbit(x.view(float))


@pytest.mark.parametrize("n", [2, 5, 40, 300])
@pytest.mark.parametrize("damping", [0.0, 1e-3])
def test_stacked_call_is_one_call_per_frequency_to_the_bit(n, damping):
    system = _chain(n, damping, seed=n)
    rng = np.random.default_rng(1)
    omega = np.sort(rng.uniform(0.0, 30.0, 64))
    rhs = np.broadcast_to(rng.normal(size=n) + 1j * rng.normal(size=n), (64, n))
    sub, main, _ = _diagonals(system)
    each = tridiagonal._gtsv_each((sub, main, sub), omega, omega * omega, rhs)
    for sup in (sub, tuple(a.copy() for a in sub)):  # one off-diagonal object, or two
        stacked = tridiagonal._gtsv_stacked((sub, main, sup), omega, omega * omega, rhs)
        for a, b in zip(_bits(stacked), _bits(each)):
            np.testing.assert_array_equal(a, b)


def test_a_singular_frequency_is_inf_and_the_others_are_solved():
    """Undamped, exactly at a natural frequency of a 2-mass chain: one row is singular."""
    system = LinearSystem.chain([1.0, 1.0], [1.0, 0.0, 1.0])  # two uncoupled unit oscillators
    omega = np.array([0.5, 1.0, 2.0])
    x = tridiagonal._gtsv_stacked(_diagonals(system), omega, omega * omega, np.ones((3, 2)))
    assert np.all(np.isinf(x[1]))
    np.testing.assert_allclose(x[[0, 2]].real, [[4 / 3, 4 / 3], [-1 / 3, -1 / 3]], rtol=1e-15)


@pytest.mark.parametrize("n", [3, 40, 120])
def test_chain_from_its_bands_is_dense_lu_with_non_proportional_damping(n, monkeypatch):
    """The LAPACK path (forced) and the vectorised elimination, both against np.linalg.solve."""
    system = _chain(n, 1e-3, seed=3)
    force = np.zeros(n, dtype=complex)
    force[[0, n // 2]] = [1.0, 0.5j]
    omega = np.linspace(0.0, 40.0, 17)
    A = system.K - (omega**2)[:, None, None] * system.M + 1j * omega[:, None, None] * system.C
    exact = np.linalg.solve(A, np.broadcast_to(force, (omega.size, n))[..., None])[..., 0]
    for cheaper in (lambda n, k: False, lambda n, k: True):  # LAPACK, then vectorised
        monkeypatch.setattr(tridiagonal, "_batched_thomas_is_cheaper", cheaper)
        x = frequency_response(system, force, omega)
        scale = np.max(np.abs(exact), axis=1, keepdims=True)  # relative to the largest entry
        assert np.max(np.abs(x - exact) / scale) < 1e-10


@pytest.mark.parametrize("batched", [False, True])
@pytest.mark.parametrize(("damping", "power"), [(0.0, 0), (1e-3, 0), (1e-3, 2), (0.0, 2)])
def test_entries_are_those_of_the_full_solve_to_the_bit(damping, power, batched, monkeypatch):
    """Poles included (undamped: inf at the natural frequencies); both eliminations."""
    monkeypatch.setattr(tridiagonal, "_batched_thomas_is_cheaper", lambda n, k: batched)
    n = 30
    system = _chain(n, damping, seed=4)
    force = np.zeros(n, dtype=complex)
    force[[0, 7]] = [1.0, -0.5]
    modes = sweep_modes(system, force)
    engine = DynamicStiffness(system, force, modes, power)
    rng = np.random.default_rng(2)
    omega = np.concatenate([rng.uniform(0.0, 1.1 * modes.highest, 200), modes.omega, [0.0]])
    dofs = rng.integers(0, n, omega.size)
    full = engine.solve(omega)[np.arange(omega.size), dofs]
    got = engine.entries(omega, dofs)
    for a, b in zip(_bits(got), _bits(full)):
        np.testing.assert_array_equal(a, b)
    assert np.isinf(got).any() == (damping == 0.0)


def test_chain_sweep_is_the_sweep_of_its_matrices_and_assembles_none():
    """A 40-DOF chain with non-proportional damping: peaks, half-power points and notches
    from its bands (its entries by continued fractions) equal those of
    LinearSystem(M, C, K) (the same numbers given as dense matrices): frequencies to the
    refinement's tolerance, amplitudes to rounding; the chain's own M, C, K are never
    assembled."""
    chain = _chain(40, 2e-4, seed=5)
    force = np.zeros(40)
    force[0] = 1.0
    omega = np.linspace(0.0, 1.1 * sweep_modes(chain, force + 0j).highest, 400)
    fast = sweep(chain, force, omega)
    assert not {"M", "C", "K"} & set(chain.__dict__)
    dense = sweep(LinearSystem(chain.M, chain.C, chain.K), force, omega)
    assert len(fast.resonances) == len(dense.resonances) > 20
    assert len(fast.antiresonances) == len(dense.antiresonances) > 20
    for a, b in zip(fast.resonances + fast.antiresonances, dense.resonances + dense.antiresonances):
        assert a.dof == b.dof
        assert a.omega == pytest.approx(b.omega, rel=4 * REFINE_RTOL)  # each within 2 tol
        assert a.amplitude == pytest.approx(b.amplitude, rel=1e-12)
    for a, b in zip(fast.resonances, dense.resonances):
        assert (a.q is None) == (b.q is None)
        assert a.q is None or a.q == pytest.approx(b.q, rel=4 * REFINE_RTOL)
    # the chain's response comes from its continued fractions: more accurate than the LU of
    # the assembled matrices (2e-12 of the largest entry here; see test_chain_entries)
    np.testing.assert_allclose(
        fast.response, dense.response, atol=1e-11 * np.abs(dense.response).max()
    )


@pytest.mark.parametrize(
    "n",
    [3_000, pytest.param(10_000, marks=pytest.mark.slow)],  # traced loops are slow
)
@pytest.mark.parametrize("dampers", [0.1, 0.0])
def test_a_large_chain_is_built_and_solved_without_an_n_by_n_array(n, dampers):
    """An n x n float array alone is 72 MB at 3,000 DOF, 800 MB at 10,000; the chain, its
    engine and a solve (by continued fractions; without dampers, poles, the pivoted solve,
    refined: its spread passes 1e3) stay far below (a memory bound, not a timing test)."""
    tracemalloc.start()
    system = LinearSystem.chain(np.ones(n), np.full(n + 1, 1e4), np.full(n + 1, dampers))
    force = np.zeros(n)
    force[0] = 1.0
    x = frequency_response(system, force, np.linspace(1.0, 200.0, 3))
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert x.shape == (3, n) and np.all(np.isfinite(x))
    assert not {"M", "C", "K"} & set(system.__dict__)
    assert peak < 2_000 * n  # n x n float: 8 n^2 bytes


def test_a_chain_assembles_its_matrices_when_asked():
    system = _chain(4, 1e-3, seed=6)
    assert not {"M", "C", "K"} & set(system.__dict__)
    for band, matrix in zip(system.bands, (system.M, system.C, system.K)):
        np.testing.assert_array_equal(matrix, band.dense())
    assert system.K is system.K  # assembled once
    with pytest.raises(ValueError, match="read-only"):
        system.K[0, 0] = 1.0

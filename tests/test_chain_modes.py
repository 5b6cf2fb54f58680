"""Chain-like systems (springmass.frequency.chain_modes): modes and zeros without dense
eigensolvers, against the dense ones."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.frequency import modes as sweep_mode_module
from springmass.frequency.antiresonances import numerator_zeros
from springmass.frequency.chain_modes import (
    LARGE_CHAIN_DOF,
    chain_eigenpairs,
    chain_eigenvalues,
    chain_mode_shapes,
    chain_zeros,
    is_chain_like,
    soft_eigenvalues,
    tridiagonal_bands,
)
from springmass.frequency.stiffness import DynamicStiffness
from springmass.modal import modal_analysis
from springmass.system import LinearSystem


def _chain(n, seed=1, walls=2):  # n > LARGE_CHAIN_DOF: the sub-chain rule applies
    rng = np.random.default_rng(seed)
    springs = rng.uniform(50.0, 150.0, n + walls - 1)
    return LinearSystem.chain(rng.uniform(0.5, 2.0, n), springs, 1e-3 * springs)


def test_eigenpairs_are_the_dense_ones():
    system = _chain(30)
    bands = tridiagonal_bands(system)
    lam, phi = chain_eigenpairs(bands[0], bands[2])
    dense = modal_analysis(system)
    np.testing.assert_allclose(np.sqrt(lam), dense.natural_frequencies, rtol=1e-12)
    np.testing.assert_allclose(phi.T @ system.M @ phi, np.eye(30), atol=1e-12)
    np.testing.assert_allclose(system.K @ phi, system.M @ phi * lam, atol=1e-9 * lam[-1])


@pytest.mark.parametrize(("load", "dof"), [(0, 0), (0, 7), (5, 5), (12, 3), (29, 0)])
def test_zeros_are_those_of_the_bordered_pencil(load, dof):
    """The sub-chains' natural frequencies are the zeros QZ finds of the bordered pencil."""
    system = _chain(30, seed=load + 7 * dof)
    force = np.zeros(30, dtype=complex)
    force[load] = 2.0
    engine = DynamicStiffness(system, force)
    assert engine.chain_like
    assert engine.n > LARGE_CHAIN_DOF
    fast = numerator_zeros(engine, dof, 1.0, 0.0, 1e3)
    engine.chain_like = False  # the dense QZ
    dense = numerator_zeros(engine, dof, 1.0, 0.0, 1e3)
    assert len(fast) == len(dense) == 29 - abs(load - dof)
    np.testing.assert_allclose(fast, dense, rtol=1e-9)


def test_rule_does_not_apply_to_a_spread_load_or_a_cut_link():
    (M, _, K) = tridiagonal_bands(_chain(6))
    assert chain_zeros(M, K, np.array([1.0, 1.0, 0, 0, 0, 0]), 3) is None
    (M, _, K) = tridiagonal_bands(LinearSystem.chain(np.ones(4), [1.0, 1.0, 0.0, 1.0, 1.0]))
    assert chain_zeros(M, K, np.array([1.0, 0, 0, 0]), 3) is None
    assert chain_zeros(M, K, np.array([1.0, 0, 0, 0]), 1) is not None


def test_only_diagonal_mass_and_tridiagonal_stiffness_count():
    system = _chain(5)
    assert is_chain_like(system.M, system.K, system.C)
    full = np.ones((5, 5)) + 5 * np.eye(5)
    assert not is_chain_like(full, system.K, system.C)
    assert not is_chain_like(system.M, full, system.C)
    assert not is_chain_like(np.eye(1), np.eye(1), np.eye(1))


def test_inverse_iteration_gives_the_shapes_of_eigh():
    """300 random masses and springs: every shape by two steps of inverse iteration equals
    eigh_tridiagonal's to 1e-11 (up to sign), mass-orthonormal to 1e-12."""
    system = _chain(300, seed=4)
    M, _, K = tridiagonal_bands(system)
    _, phi = chain_eigenpairs(M, K)
    shapes = chain_mode_shapes(M, K, chain_eigenvalues(M, K))
    signs = np.sign(np.sum(shapes * phi, axis=0))
    np.testing.assert_allclose(shapes * signs, phi, atol=1e-11 * np.max(np.abs(phi)))
    gram = (shapes * M.main[:, None]).T @ shapes
    np.testing.assert_allclose(gram, np.eye(300), atol=1e-12)


def test_inverse_iteration_spans_a_repeated_frequency():
    """Two identical stretches, no spring between them: every frequency is double. The two
    shapes of each are mass-orthonormal and satisfy K phi = lambda M phi to 1e-12."""
    springs = np.r_[np.full(5, 100.0), 0.0, np.full(5, 100.0)]
    system = LinearSystem.chain(np.ones(10), springs)
    M, _, K = tridiagonal_bands(system)
    lam = chain_eigenvalues(M, K)
    shapes = chain_mode_shapes(M, K, lam)
    np.testing.assert_allclose(shapes.T @ shapes, np.eye(10), atol=1e-12)
    residual = K.dense() @ shapes - shapes * lam[None, :]
    assert np.max(np.abs(residual)) <= 1e-12 * np.max(lam)


def test_sweep_modes_of_a_large_chain_by_blocks_are_those_of_all_shapes(monkeypatch):
    """A 400-DOF chain (non-proportional damping, load inside) by blocks of shapes: the same
    groups, participation and peak DOFs as with every shape at once; frequencies and
    damping ratios to 1e-9 (two eigensolvers' rounding of the lowest modes)."""
    system = _chain(400, seed=6)
    force = np.zeros(400, dtype=complex)
    force[150] = 1.0
    whole = sweep_mode_module.sweep_modes(system, force)
    monkeypatch.setattr(sweep_mode_module, "BLOCKED_SHAPES_DOF", 100)
    blocks = sweep_mode_module.sweep_modes(system, force)
    np.testing.assert_allclose(blocks.omega, whole.omega, rtol=1e-9)
    np.testing.assert_allclose(blocks.zeta, whole.zeta, rtol=1e-9)
    for name in ("participates", "peak_dof", "undamped", "multiplicity", "first"):
        np.testing.assert_array_equal(getattr(blocks, name), getattr(whole, name))


def test_soft_eigenvalues_are_those_of_the_exact_inertia():
    """A soft mount (1e-6 to 1 N/m) under stiff links (1e8 to 1e12 N/m): the tridiagonal
    eigenvalues of the lowest modes are up to 25% off; from the elements, each within
    4e-15 of the exact rational bisection."""
    from test_frequency import exact_chain_frequencies

    rng = np.random.default_rng(0)
    for _ in range(6):
        n = int(rng.integers(2, 7))
        masses = 10.0 ** rng.uniform(-1, 1, n)
        links = 10.0 ** rng.uniform(8, 12, n - 1 + int(rng.integers(0, 2)))
        springs = np.r_[10.0 ** rng.uniform(-6, 0), links]
        system = LinearSystem.chain(masses, springs)
        M, _, K = tridiagonal_bands(system)
        exact = exact_chain_frequencies(masses, springs) ** 2
        found = soft_eigenvalues(system.elements, chain_eigenvalues(M, K), n)
        np.testing.assert_allclose(found, exact, rtol=4e-15)


#: The lowest natural frequency [rad/s] of 60 unit masses on a 1 N/m mount under 1e10 N/m
#: links, free at the other end: bisection on the inertia of K - lambda M in 80-digit
#: decimal arithmetic (the rigid bounce sqrt(1/60) = 0.12909944487... less the links' give).
SOFT_BOUNCE = 0.12909944474769067374


@pytest.mark.parametrize("blocks", [False, True])
def test_a_soft_chain_keeps_to_its_bands_and_its_digits(monkeypatch, blocks):
    """The soft mode from the elements, with shapes all at once or by blocks: its frequency
    to 1e-14 of the exact one, and no M, C, K assembled. Regression: the dense inverse
    problem, the fallback until now (and O(n^3) at any size), gave 0.1290993220, 9.5e-7
    off; the other modes are those of the tridiagonal problem, to 1e-12."""
    n = 60
    springs = np.r_[1.0, np.full(n - 1, 1e10)]  # a free end: the soft mode bounces
    chain = LinearSystem.chain(np.ones(n), springs, 1e-6 * springs)
    force = np.zeros(n, dtype=complex)
    force[0] = 1.0
    if blocks:
        monkeypatch.setattr(sweep_mode_module, "BLOCKED_SHAPES_DOF", 50)
    modes = sweep_mode_module.sweep_modes(chain, force)
    assert not {"M", "C", "K"} & set(chain.__dict__)
    assert modes.omega[0] == pytest.approx(SOFT_BOUNCE, rel=1e-14)
    M, _, K = tridiagonal_bands(chain)
    np.testing.assert_allclose(modes.omega[1:], np.sqrt(chain_eigenvalues(M, K)[1:]), rtol=1e-12)

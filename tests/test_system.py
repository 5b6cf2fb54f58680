"""LinearSystem validation and the chain assembly."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.system import HarmonicForce, LinearSystem, chain_matrix, modal_damping


def test_chain_with_walls_at_both_ends():
    s = LinearSystem.chain([2, 3], [1, 1, 0.5], [0.002, 0.001, 0.0005])
    np.testing.assert_array_equal(s.K, [[2, -1], [-1, 1.5]])
    np.testing.assert_array_equal(s.C, [[0.003, -0.001], [-0.001, 0.0015]])
    np.testing.assert_array_equal(s.M, np.diag([2, 3]))


def test_chain_left_wall_only_is_the_papers_matrices():
    # NOTES.md 6: wall - k1 - m1 - k2 - m2 with k1 = k2 = 1, c1 = 0.002, c2 = 0.001
    s = LinearSystem.chain([2, 3], [1, 1], [0.002, 0.001])
    np.testing.assert_array_equal(s.K, [[2, -1], [-1, 1]])
    np.testing.assert_allclose(s.C, [[0.003, -0.001], [-0.001, 0.001]], rtol=0, atol=1e-18)


def test_chain_matrix_single_mass():
    np.testing.assert_array_equal(chain_matrix(np.array([4.0]), 1), [[4.0]])
    np.testing.assert_array_equal(chain_matrix(np.array([4.0, 1.0]), 1), [[5.0]])


@pytest.mark.parametrize(
    ("M", "C", "K", "match"),
    [
        ([[1, 0], [0, 1]], [[0, 0], [0, 0]], [[1, 2], [0, 1]], "`K` must be symmetric"),
        ([[1, 0], [0, -1]], [[0, 0], [0, 0]], [[1, 0], [0, 1]], "`M` must be positive definite"),
        ([[1, 0], [0, 1]], [[0, 0], [0, 0]], [[1, 0], [0, -1]], "`K` must be positive semi"),
        ([[1, 0], [0, 1]], [[-1, 0], [0, 0]], [[1, 0], [0, 1]], "`C` must be positive semi"),
        ([[1, 0], [0, 1]], [[0]], [[1, 0], [0, 1]], "must have the same size"),
        ([[1, 0, 0], [0, 1, 0]], [[0]], [[1]], "`M` must be a square matrix"),
        ([[np.nan]], [[0]], [[1]], "`M` must contain only finite"),
    ],
)
def test_invalid_matrices_are_named(M, C, K, match):
    with pytest.raises(ValueError, match=match):
        LinearSystem(M, C, K)


def test_chain_counts_checked():
    with pytest.raises(ValueError, match=r"`springs` must have 2 .* or 3"):
        LinearSystem.chain([1, 1], [1])
    with pytest.raises(ValueError, match="`dampers` must have as many entries"):
        LinearSystem.chain([1, 1], [1, 1], [0.1])


def test_state_matrices_one_dof():
    A, B = LinearSystem.single(2.0, 0.4, 8.0).state_matrices()
    np.testing.assert_allclose(A, [[0, 1], [-4, -0.2]], rtol=0, atol=1e-15)
    np.testing.assert_allclose(B, [[0], [0.5]], rtol=0, atol=1e-15)


def test_energy():
    s = LinearSystem.single(2.0, 0.0, 8.0)
    assert s.energy(np.array([0.5]), np.array([1.0])) == pytest.approx(0.5 * 2 + 0.5 * 8 * 0.25)


def test_harmonic_force_quadrature():
    f = HarmonicForce([2.0], 1.5, 0.4)
    t = np.linspace(0, 10, 7)
    Q = f.quadrature
    expected = Q @ np.vstack((np.cos(1.5 * t), np.sin(1.5 * t)))
    np.testing.assert_allclose(f(t)[:, 0], expected[0], rtol=0, atol=1e-14)


def test_modal_damping_gives_the_ratios(paper_two_dof):
    import scipy.linalg

    M, K = paper_two_dof.M, paper_two_dof.K
    C = modal_damping(M, K, [0.02, 0.05])
    lam, phi = scipy.linalg.eigh(K, M)
    modal_c = phi.T @ C @ phi
    np.testing.assert_allclose(
        np.diag(modal_c), 2 * np.array([0.02, 0.05]) * np.sqrt(lam), rtol=1e-12
    )
    np.testing.assert_allclose(modal_c - np.diag(np.diag(modal_c)), 0, atol=1e-15)

"""LinearSystem validation and the chain assembly."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from springmass.system import HarmonicForce, LinearSystem, chain_matrix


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


def test_chain_keeps_its_elements_and_a_matrix_system_has_none():
    """The sweep needs a chain's own springs: K[0, 0] = 0.1 + 1e12 is rounded."""
    s = LinearSystem.chain([1, 2], [0.1, 1e12], [0.0, 3.0])
    assert s.K[0, 0] - 1e12 == 0.0999755859375  # K holds the rounded sum, the elements 0.1
    np.testing.assert_array_equal(s.elements.masses, [1.0, 2.0])
    np.testing.assert_array_equal(s.elements.springs, [0.1, 1e12])
    np.testing.assert_array_equal(s.elements.dampers, [0.0, 3.0])
    with pytest.raises(ValueError, match="read-only"):
        s.elements.springs[0] = 1.0
    assert LinearSystem(s.M, s.C, s.K).elements is None
    assert dataclasses.replace(s, K=2 * s.K).elements is None  # the new matrices are the system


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


def test_scalars_are_one_degree_of_freedom():
    """Issue 9, item 9: LinearSystem(1.0, 0.0, 1.0) was accepted, then IndexError."""
    s = LinearSystem(2.0, 0.4, 8.0)
    assert s.n_dof == 1
    np.testing.assert_array_equal(s.M, [[2.0]])
    A, _ = s.state_matrices()
    np.testing.assert_allclose(A, LinearSystem.single(2.0, 0.4, 8.0).state_matrices()[0])


@pytest.mark.parametrize(
    ("M", "C", "K", "match"),
    [
        ("a", 0.0, 1.0, r"`M` must hold real numbers; got 'a'"),
        (1.0, None, 1.0, r"`C` must hold real numbers; got None"),
        (
            [[1j]],
            [[0]],
            [[1]],
            r"`M` must hold real numbers in a rectangular array; got \[\[1j\]\]",
        ),
        ([[1, 0], [0]], [[0]], [[1]], r"`M` must hold real numbers in a rectangular array"),
        (1.0, 0.0, np.ones((1, 1, 1)), r"`K` must be a square matrix; got shape \(1, 1, 1\)"),
        (1.0, 0.0, np.inf, r"`K` must contain only finite numbers"),
    ],
)
def test_wrong_types_are_named(M, C, K, match):
    with pytest.raises(ValueError, match=match):
        LinearSystem(M, C, K)


@pytest.mark.parametrize(
    ("args", "match"),
    [
        (([], []), r"`masses` must be a non-empty vector of shape \(n,\); got shape \(0,\)"),
        (([[1.0, 1.0]], [1.0, 1.0]), r"`masses` must be a non-empty vector .* got shape \(1, 2\)"),
        (([1.0], "k"), r"`springs` must hold real numbers; got 'k'"),
        (([1.0], [np.nan]), r"`springs` must be finite and >= 0"),
        (([1.0], [1.0], [-0.1]), r"`dampers` must be finite and >= 0"),
    ],
)
def test_chain_arguments_are_named(args, match):
    with pytest.raises(ValueError, match=match):
        LinearSystem.chain(*args)


@pytest.mark.parametrize(
    ("args", "match"),
    [
        (([1.0], "a"), r"`omega` must hold real numbers; got 'a'"),
        (([1.0], None), r"`omega` must hold real numbers; got None"),
        (([1.0], -1.0), r"`omega` must be finite and >= 0; got -1"),
        (([1.0], [1.0, 2.0]), r"`omega` must be one number; got shape \(2,\)"),
        (([1.0], 1.0, 1j), r"`phase` must hold real numbers in a rectangular array; got 1j"),
        (([1.0], 1.0, np.inf), r"`phase` must be a finite number; got inf"),
        (([[1.0]], 1.0), r"`amplitude` must be a finite vector of shape \(n,\)"),
        ((["a"], 1.0), r"`amplitude` must hold real numbers in a rectangular array"),
    ],
)
def test_harmonic_force_arguments_are_named(args, match):
    with pytest.raises(ValueError, match=match):
        HarmonicForce(*args)


def test_energy_checks_the_shape_of_the_state():
    system = LinearSystem.single(2.0, 0.0, 8.0)
    with pytest.raises(ValueError, match=r"`x` must have shape \(\.\.\., 1\); got \(3, 2\)"):
        system.energy(np.ones((3, 2)), np.ones((3, 2)))
    np.testing.assert_allclose(system.energy(np.full((4, 1), 0.5), np.ones((4, 1))), 2.0)

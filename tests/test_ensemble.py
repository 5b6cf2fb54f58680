"""Stacked members: responses and peaks against closed forms and the one-member solvers."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.ensemble import (
    displacement_metrics,
    lowest_frequencies,
    stacked_peaks,
    stacked_response,
)
from springmass.modal import modal_analysis
from springmass.system import LinearSystem, chain_matrix


def _one_dof(k, c, m=1.0):
    k = np.asarray(k, dtype=float)
    return (
        np.full((k.size, 1, 1), m),
        np.asarray(c, dtype=float).reshape(-1, 1, 1),
        k.reshape(-1, 1, 1),
    )


def test_one_dof_peak_is_the_closed_form():
    # |X| = F / k / sqrt((1 - r^2)^2 + (2 zeta r)^2): largest F / (2 zeta k sqrt(1 - zeta^2))
    # at omega_n sqrt(1 - 2 zeta^2), found between the grid points of a coarse grid
    k = np.array([900.0, 1000.0, 1100.0, 2500.0])
    zeta = np.array([0.01, 0.05, 0.2, 0.5])
    M, C, K = _one_dof(k, 2 * zeta * np.sqrt(k))
    omega = np.broadcast_to(np.linspace(1.0, 100.0, 51), (4, 51))
    peak, where = stacked_peaks(M, C, K, np.array([3.0]), omega)
    np.testing.assert_allclose(peak[:, 0], 3.0 / (2 * zeta * k * np.sqrt(1 - zeta**2)), rtol=1e-12)
    np.testing.assert_allclose(where[:, 0], np.sqrt(k) * np.sqrt(1 - 2 * zeta**2), rtol=1e-7)


def test_a_peak_at_the_end_of_the_range_has_no_frequency():
    # zeta = 0.8 > 1/sqrt(2): the static response is the largest, at the range's start
    M, C, K = _one_dof([100.0], [2 * 0.8 * 10.0])
    omega = np.linspace(0.5, 50.0, 100)[None, :]
    peak, where = stacked_peaks(M, C, K, np.array([1.0]), omega)
    assert np.isnan(where[0, 0])
    np.testing.assert_allclose(peak[0, 0], 1.0 / np.abs(100.0 - 0.25 + 1j * 0.5 * 16.0), rtol=1e-14)


@pytest.mark.parametrize("n", [2, 3])
def test_stacked_response_is_each_members_solve(n):
    rng = np.random.default_rng(3)
    springs, dampers = rng.uniform(1, 5, (6, n + 1)), rng.uniform(0.01, 0.1, (6, n + 1))
    masses = rng.uniform(0.5, 2.0, (6, n))
    M = np.zeros((6, n, n))
    M[:, np.arange(n), np.arange(n)] = masses
    C, K = chain_matrix(dampers, n), chain_matrix(springs, n)
    F = np.arange(1.0, n + 1)
    omega = np.broadcast_to(np.linspace(0.1, 4.0, 37), (6, 37))
    X = stacked_response(M, C, K, F, omega)
    for b in range(6):
        system = LinearSystem.chain(masses[b], springs[b], dampers[b])
        np.testing.assert_array_equal(system.K, K[b])
        np.testing.assert_array_equal(system.C, C[b])
        for p, w in enumerate(omega[b]):
            expected = np.linalg.solve(system.K - w**2 * system.M + 1j * w * system.C, F)
            np.testing.assert_allclose(X[b, p], expected, rtol=1e-12)


def test_stacked_peaks_do_not_depend_on_the_stack():
    rng = np.random.default_rng(5)
    springs = rng.uniform(1, 5, (10, 3))
    M = np.broadcast_to(np.eye(2), (10, 2, 2)).copy()
    K, C = chain_matrix(springs, 2), 0.02 * chain_matrix(springs, 2)
    omega = np.broadcast_to(np.linspace(0.1, 4.0, 80), (10, 80))
    whole = stacked_peaks(M, C, K, np.array([1.0, 0.0]), omega)
    parts = [
        stacked_peaks(
            M[i : i + 3], C[i : i + 3], K[i : i + 3], np.array([1.0, 0.0]), omega[i : i + 3]
        )
        for i in range(0, 10, 3)
    ]
    for w, p in zip(whole, zip(*parts)):
        np.testing.assert_array_equal(w, np.concatenate(p))


def test_lowest_frequencies_are_the_modal_analysis():
    springs = np.array([[1.0, 2.0, 3.0], [4.0, 1.0, 0.5]])
    masses = np.array([[1.0, 2.0], [0.5, 3.0]])
    M = np.zeros((2, 2, 2))
    M[:, [0, 1], [0, 1]] = masses
    K = chain_matrix(springs, 2)
    expected = [
        modal_analysis(LinearSystem.chain(m, k)).lowest_frequency for m, k in zip(masses, springs)
    ]
    np.testing.assert_allclose(lowest_frequencies(M, K), expected, rtol=1e-12)


def test_displacement_metrics():
    t = np.linspace(0, 2 * np.pi, 10001)
    x = np.column_stack([np.cos(t), 2 * np.sin(t)])
    largest, rms = displacement_metrics(x)
    np.testing.assert_allclose(largest, [1.0, 2.0], rtol=1e-8)
    np.testing.assert_allclose(rms, [1 / np.sqrt(2), np.sqrt(2)], rtol=1e-3)

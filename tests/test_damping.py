"""Damping builders: Rayleigh and modal damping against their definitions."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.damping import modal_damping, rayleigh_damping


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


@pytest.mark.parametrize(
    ("ratios", "match"),
    [
        (-0.1, r"`ratios` must be finite and >= 0; got \[-0.1\]"),
        ([np.nan], r"`ratios` must be finite and >= 0; got \[nan\]"),
        ([0.1, 0.2, 0.3], r"`ratios` must be one value or one per mode \(2\); got shape \(3,\)"),
        ("x", r"`ratios` must hold real numbers; got 'x'"),
    ],
)
def test_modal_damping_ratios_are_checked(paper_two_dof, ratios, match):
    with pytest.raises(ValueError, match=match):
        modal_damping(paper_two_dof.M, paper_two_dof.K, ratios)


def test_rayleigh_coefficients_are_checked():
    np.testing.assert_array_equal(rayleigh_damping([[2.0]], [[8.0]], 0.5, 0.25), [[3.0]])
    with pytest.raises(ValueError, match=r"`alpha` must be >= 0; got -1"):
        rayleigh_damping([[1.0]], [[1.0]], -1, 0.0)
    with pytest.raises(ValueError, match=r"`beta` must be a finite number; got nan"):
        rayleigh_damping([[1.0]], [[1.0]], 0.0, np.nan)
    with pytest.raises(ValueError, match=r"`M` and `K` must have the same size"):
        rayleigh_damping(np.eye(2), [[1.0]], 0.1, 0.1)

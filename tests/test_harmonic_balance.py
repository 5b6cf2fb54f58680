"""Harmonic balance with AFT: the transform, the residual, its exact Jacobian, and the
one-harmonic Duffing relation."""

from __future__ import annotations

import numpy as np
import pytest
from hb_forces import Cubic, QuadraticDamping, Sum, duffing

from springmass.nonlinear.aft import FourierBasis, default_samples
from springmass.nonlinear.continuation import follow
from springmass.nonlinear.harmonic_balance import (
    HarmonicBalance,
    NotConverged,
    harmonic_amplitudes,
    peak_amplitudes,
    time_response,
)
from springmass.system import LinearSystem

RNG = np.random.default_rng(14)


def test_default_samples_resolve_a_cubic():
    for H in (1, 2, 7, 20):
        N = default_samples(H)
        assert N >= 6 * H + 1 and N & (N - 1) == 0


def test_project_inverts_synthesis():
    basis = FourierBasis(5)
    Z = RNG.normal(size=(11, 3))
    np.testing.assert_allclose(basis.project(basis.synthesis @ Z), Z, atol=1e-14)


@pytest.mark.parametrize(("harmonics", "samples"), [(4, 32), (7, 64), (3, 7), (5, 11)])
def test_galerkin_matrix_is_the_projection_of_the_product(harmonics, samples):
    # also with N = 2H + 1 and N < 4H + 1, where the product aliases: P keeps it exactly
    basis = FourierBasis(harmonics, samples)
    a = RNG.normal(size=(samples, 3))
    Y = RNG.normal(size=basis.size)
    P = basis.galerkin(a)
    assert P.shape == (basis.size, basis.size, 3)
    for i in range(3):
        direct = basis.project(a[:, i] * (basis.synthesis @ Y))
        np.testing.assert_allclose(P[:, :, i] @ Y, direct, atol=1e-13)


def test_cubic_projection_is_exact_from_4h_plus_1_samples():
    # x = a cos t: x^3 = 3/4 a^3 cos t + 1/4 a^3 cos 3t, exactly, with no aliasing
    H = 3
    Z = np.zeros((2 * H + 1, 1))
    Z[1] = 2.0
    for N in (4 * H + 1, 64):
        basis = FourierBasis(H, N)
        c = basis.project((basis.synthesis @ Z) ** 3)
        expected = np.zeros_like(c)
        expected[1], expected[5] = 0.75 * 8, 0.25 * 8
        np.testing.assert_allclose(c, expected, atol=1e-13)


@pytest.mark.parametrize(
    ("harmonics", "samples", "match"),
    [
        (0, None, "`harmonics` must be a whole number in 1..64"),
        (65, None, "`harmonics` must be a whole number in 1..64"),
        (7, 10, r"`samples` must be a whole number in 15..4096"),
    ],
)
def test_basis_limits(harmonics, samples, match):
    with pytest.raises(ValueError, match=match):
        FourierBasis(harmonics, samples)


def test_problem_input_errors():
    S = LinearSystem.single(1.0, 0.1, 1.0)
    with pytest.raises(ValueError, match=r"`amplitude` must be a finite vector of shape \(1,\)"):
        HarmonicBalance(S, duffing(1.0), [1.0, 2.0])
    with pytest.raises(ValueError, match="`force` must have a `force"):
        HarmonicBalance(S, object(), [1.0])
    big = LinearSystem(np.eye(40), np.eye(40), np.eye(40))
    with pytest.raises(ValueError, match="gives 5160 unknowns; at most 3000"):
        HarmonicBalance(big, Cubic(1.0, np.eye(40)[0]), np.ones(40), harmonics=64)
    with pytest.raises(ValueError, match="`omega` must be a finite number > 0"):
        HarmonicBalance(S, duffing(1.0), [1.0]).solve(-1.0)


def _two_dof():
    S = LinearSystem([[1.0, 0], [0, 0.5]], [[0.08, -0.02], [-0.02, 0.04]], [[3.0, -1.0], [-1, 1]])
    force = Sum(Cubic(0.7, [1.0, 0.0]), Cubic(0.3, [1.0, -1.0]), QuadraticDamping(0.05, [0, 1.0]))
    return S, force


def test_jacobian_is_exact_against_finite_differences():
    S, force = _two_dof()
    hb = HarmonicBalance(S, force, [0.4, 0.1], harmonics=5)
    z = 0.3 * RNG.normal(size=hb.size)
    omega, h = 1.3, 1e-6
    lin = hb.linearize(z, omega)
    fd = np.column_stack(
        [
            (hb.residual(z + h * e, omega) - hb.residual(z - h * e, omega)) / (2 * h)
            for e in np.eye(hb.size)
        ]
    )
    np.testing.assert_allclose(lin.jacobian, fd, atol=1e-7)
    fd_omega = (hb.residual(z, omega + h) - hb.residual(z, omega - h)) / (2 * h)
    np.testing.assert_allclose(lin.omega_derivative, fd_omega, atol=1e-7)
    np.testing.assert_allclose(lin.residual, hb.residual(z, omega), atol=1e-14)


def test_without_nonlinearity_harmonic_balance_is_the_linear_response():
    S, _ = _two_dof()
    F = np.array([0.4, 0.1])
    hb = HarmonicBalance(S, Cubic(0.0, [1.0, 0.0]), F, harmonics=3)
    for omega in (0.3, 1.1, 2.5):
        z, _ = hb.solve(omega)
        X = np.linalg.solve(S.K - omega**2 * S.M + 1j * omega * S.C, F)
        Z = hb.shape(z)
        np.testing.assert_allclose(Z[1] - 1j * Z[2], X, rtol=1e-12)
        np.testing.assert_allclose(np.delete(Z, [1, 2], axis=0), 0, atol=1e-14)


def test_converged_solution_satisfies_the_ode_in_time():
    # H = 15 on a smooth 2-DOF (cubic springs): the ODE's own residual between the samples
    S, _ = _two_dof()
    force = Sum(Cubic(0.7, [1.0, 0.0]), Cubic(0.3, [1.0, -1.0]))
    F = np.array([0.4, 0.1])
    hb = HarmonicBalance(S, force, F, harmonics=15)
    omega = 1.2
    z, _ = hb.solve(omega)
    Z = hb.shape(z)
    D = hb.basis.derivative
    theta = np.linspace(0, 2 * np.pi, 97)
    x = time_response(Z, theta)
    v = omega * time_response(D @ Z, theta)
    a = omega**2 * time_response(D @ D @ Z, theta)
    r = a @ S.M + v @ S.C + x @ S.K + force.force(x, v) - np.outer(np.cos(theta), F)
    assert np.abs(r).max() < 1e-9 * np.abs(F).max()


def test_one_harmonic_duffing_relation_at_every_point():
    m, c, k, k3, F = 1.5, 0.15, 2.0, 0.8, 0.6
    hb = HarmonicBalance(LinearSystem.single(m, c, k), duffing(k3), [F], harmonics=1)
    path = follow(hb, 0.5, 2.5)
    assert path.complete and len(path.folds) == 2
    Z = path.z.reshape(len(path.omega), 3)
    A, w = np.hypot(Z[:, 1], Z[:, 2]), path.omega
    relation = ((k - m * w**2) * A + 0.75 * k3 * A**3) ** 2 + (c * w * A) ** 2
    np.testing.assert_allclose(relation, F**2, rtol=1e-9, atol=0)
    assert np.abs(Z[:, 0]).max() < 1e-14  # an odd force has no mean


def test_amplitudes_and_peaks():
    Z = np.zeros((5, 1))
    Z[0], Z[1], Z[2], Z[4] = 0.5, 3.0, 4.0, -1.0
    np.testing.assert_allclose(harmonic_amplitudes(Z)[:, 0], [0.5, 5.0, 1.0])
    Z = np.zeros((3, 2))
    Z[1] = [2.0, -1.0]
    np.testing.assert_allclose(peak_amplitudes(Z), [2.0, 1.0], rtol=1e-12)


def test_not_converged_names_the_frequency():
    hb = HarmonicBalance(LinearSystem.single(1.0, 0.1, 1.0), duffing(1.0), [1.0])
    with pytest.raises(NotConverged, match=r"omega = 1.5 rad/s: \|R\| = .* after 2 Newton"):
        hb.solve(1.5, np.full(hb.size, 50.0), max_iter=2)


def test_load_ramp_finds_a_start_that_plain_newton_misses():
    hb = HarmonicBalance(LinearSystem.single(1.0, 0.2, 1.0), duffing(1.0), [1.0])
    with pytest.raises(NotConverged):
        hb.solve(0.5)
    z = hb.solve_ramped(0.5)
    assert np.linalg.norm(hb.residual(z, 0.5)) < 1e-10

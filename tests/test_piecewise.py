"""Harmonic balance of the piecewise elements: the exact switching-phase projection, Coulomb
friction against Den Hartog's exact motion, and a stop against a shooting solution."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from springmass.nonlinear import CoulombFriction, NonlinearForces, Stop
from springmass.nonlinear.backbone import backbone
from springmass.nonlinear.continuation import Settings, follow
from springmass.nonlinear.den_hartog import den_hartog
from springmass.nonlinear.harmonic_balance import (
    HarmonicBalance,
    NotConverged,
    peak_amplitudes,
    time_response,
)
from springmass.nonlinear.piecewise import Indicator, basis_at, sign_changes
from springmass.nonlinear.stability import floquet_exponents, multipliers
from springmass.system import LinearSystem

RNG = np.random.default_rng(41)


def test_indicator_against_fine_sampling_and_finite_differences():
    H = 5
    c = RNG.normal(size=2 * H + 1)
    chi = Indicator(c)
    L = 2**20  # midpoint rule on the indicator: error <= (number of switches) / L
    theta = 2 * np.pi * (np.arange(L) + 0.5) / L
    G = basis_at(theta, H)
    inside = (G @ c > 0).astype(float)
    w = np.full(2 * H + 1, 2 / L)
    w[0] = 1 / L
    np.testing.assert_allclose(chi.coefficients(), (G * w).T @ inside, atol=2e-5)
    y = RNG.normal(size=2 * H + 1)
    np.testing.assert_allclose(chi.galerkin() @ y, (G * w).T @ (inside * (G @ y)), atol=2e-5)
    h = 1e-5  # the coefficients move with the switching phases: exact derivative
    fd = np.column_stack(
        [
            (Indicator(c + h * e).coefficients() - Indicator(c - h * e).coefficients()) / (2 * h)
            for e in np.eye(2 * H + 1)
        ]
    )
    np.testing.assert_allclose(chi.moving(np.eye(2 * H + 1)), fd, atol=1e-8)


def test_a_grazing_pair_of_switches_is_found():
    # cos(theta) - (1 - 1e-9): positive on |theta| < acos(1 - 1e-9) ~ 4.5e-5, far below the grid
    c = np.zeros(3)
    c[0], c[1] = -(1 - 1e-9), 1.0
    theta, jump, before = sign_changes(c)
    half = np.arccos(1 - 1e-9)
    np.testing.assert_allclose(np.sort(np.mod(theta + np.pi, 2 * np.pi) - np.pi), [-half, half])
    assert before and sorted(jump) == [-1, 1]
    np.testing.assert_allclose(Indicator(c).coefficients()[0], half / np.pi, rtol=1e-6)


def test_den_hartog_without_viscous_damping_is_the_classic_formula():
    P, F = 1.0, 0.2
    for r in (0.8, 1.5, 2.5):
        U = np.tan(np.pi / (2 * r)) / r
        classic = np.sqrt(1 / (1 - r**2) ** 2 - (F * U / P) ** 2)
        assert den_hartog(1.0, 0.0, 1.0, F, P, r).amplitude == pytest.approx(classic, rel=1e-12)


def _friction(c=0.0, F=0.2, H=15):
    force = NonlinearForces(1, (CoulombFriction(1, (0,), F),))
    return HarmonicBalance(LinearSystem.single(1.0, c, 1.0), force, [1.0], harmonics=H)


@pytest.mark.parametrize("damping", [0.0, 0.1])
@pytest.mark.parametrize("omega", [0.8, 1.5])
def test_friction_converges_to_den_hartog(damping, omega):
    # x'' jumps at each reversal, so the truncation error falls like 1/H (measured: 0.015-0.022
    # / H on these cases); the bound 0.03 / H, and halving from H = 15 to H = 31
    exact = den_hartog(1.0, damping, 1.0, 0.2, 1.0, omega)
    errors = []
    for H in (15, 31):
        hb = _friction(damping, H=H)
        z, iterations = hb.solve(omega)
        assert iterations <= 12 and hb.invalid(z, omega) is None
        peak = peak_amplitudes(hb.shape(z), 4096)[0]
        errors.append(abs(peak - exact.amplitude) / exact.amplitude)
        assert errors[-1] < 0.03 / H
    assert 1.7 < errors[0] / errors[1] < 2.3
    # the whole period, not just the peak (phase from the load: HB's t = 0 is the load's max)
    hb = _friction(damping, H=31)
    Z = hb.shape(hb.solve(omega)[0])
    t = np.linspace(0, 2 * np.pi / omega, 513)
    x_hb = time_response(Z, omega * t + exact.phase)[:, 0]
    np.testing.assert_allclose(x_hb, exact.displacement(t), atol=3e-3 * exact.amplitude)


def test_friction_continuation_completes_and_sticking_is_refused():
    hb = _friction(0.1, H=7)
    path = follow(hb, 0.7, 3.0)
    assert path.complete
    for z, w in zip(path.z, path.omega):
        assert hb.invalid(z, w) is None
    with pytest.raises(NotConverged, match="Coulomb friction at DOF 1 sticks"):
        follow(_friction(0.1, F=0.5, H=7), 0.6, 1.0)
    # far below: no sliding solution to start from at all
    with pytest.raises(NotConverged, match="with Coulomb friction the motion may stick"):
        follow(_friction(0.1, H=7), 0.3, 1.0)


@pytest.mark.parametrize(
    ("friction", "omega", "sticks"),
    [(0.5, 0.6, True), (0.5, 0.8, False), (0.7, 0.7, True), (0.7, 1.0, False), (0.7, 1.2, True)],
)
def test_sticking_verdict_agrees_with_den_hartog(friction, omega, sticks):
    # strong friction: harmonic balance still finds a sliding solution, which it refuses
    # exactly where Den Hartog's motion without stops does not exist
    hb = _friction(0.1, F=friction, H=7)
    z, _ = hb.solve(omega)
    why = hb.invalid(z, omega)
    if sticks:
        assert f"sticks at omega = {omega:g} rad/s" in why
        with pytest.raises(ValueError, match="stick"):
            den_hartog(1.0, 0.1, 1.0, friction, 1.0, omega)
    else:
        assert why is None
        den_hartog(1.0, 0.1, 1.0, friction, 1.0, omega)


M, C, K, GAP, K_C, F_STOP = 1.0, 0.02, 1.0, 0.5, 100.0, 0.1  # configs/impact-oscillator.yaml


def _stop_rhs(omega):
    def rhs(t, s):
        x, v = s
        contact = K_C * (x - GAP) if x > GAP else 0.0
        return [v, (F_STOP * np.cos(omega * t) - C * v - K * x - contact) / M]

    return rhs


def _period(s0, omega):
    """One forcing period by DOP853 (rtol 1e-13), restarted at each contact switch."""
    rhs, T = _stop_rhs(omega), 2 * np.pi / omega

    def edge(t, s):
        return s[0] - GAP

    t, s = 0.0, np.array(s0, dtype=float)
    while True:
        sol = solve_ivp(rhs, (t, T), s, method="DOP853", rtol=1e-13, atol=1e-15, events=edge)
        hits = sol.t_events[0]
        if sol.status != 1 or not hits.size:
            return sol, sol.y[:, -1]
        t, s = hits[0], sol.y_events[0][0]
        nudge = solve_ivp(rhs, (t, min(T, t + 1e-9)), s, method="DOP853", rtol=1e-13)
        t, s = nudge.t[-1], nudge.y[:, -1]
        if t >= T:
            return sol, s


def _shooting(s0, omega):
    """The periodic orbit by Newton on the period map (finite-difference Jacobian)."""
    s = np.array(s0, dtype=float)
    for _ in range(12):
        r = _period(s, omega)[1] - s
        if np.abs(r).max() < 1e-11:
            return s
        J = np.column_stack(
            [
                (_period(s + 1e-7 * e, omega)[1] - _period(s - 1e-7 * e, omega)[1]) / 2e-7
                for e in np.eye(2)
            ]
        )
        s = s - np.linalg.solve(J - np.eye(2), r)
    raise AssertionError("shooting did not converge")


@pytest.fixture(scope="module")
def impact_curve():
    force = NonlinearForces(1, (Stop(1, (0,), GAP, K_C, "positive"),))
    hb = HarmonicBalance(LinearSystem.single(M, C, K), force, [F_STOP], harmonics=15)
    return force, follow(hb, 0.5, 2.0, Settings(max_points=2000))


def test_stop_continuation_completes_through_grazing_and_folds(impact_curve):
    _, path = impact_curve
    assert path.complete and len(path.folds) == 2
    peaks = np.abs(time_response(path.z.reshape(len(path.omega), 31, 1), np.linspace(0, 6.3, 256)))
    assert peaks.max() > 4 * GAP  # the contact branch, bent to the right far past the gap


@pytest.mark.parametrize("target", [1.5, 1.6])
def test_stop_against_the_shooting_solution(impact_curve, target):
    # measured: H = 31 errs by 8e-5 of the peak over the period, 1e-5 on the peak itself
    force, path = impact_curve
    Z15 = path.z.reshape(len(path.omega), 31)
    peak = np.abs(time_response(Z15[:, :, None], np.linspace(0, 6.3, 256))).max(axis=(1, 2))
    # the first point near the target on the contact branch (the stable one, reached first)
    i = int(np.flatnonzero((peak > 1.5) & (np.abs(path.omega - target) < 0.05))[0])
    omega = float(path.omega[i])
    hb = HarmonicBalance(LinearSystem.single(M, C, K), force, [F_STOP], harmonics=31)
    z0 = np.zeros(hb.size)
    z0[:31] = Z15[i]
    Z = hb.shape(hb.solve(omega, z0)[0])
    s0 = [
        time_response(Z, np.zeros(1))[0, 0],
        omega * time_response(hb.basis.derivative @ Z, np.zeros(1))[0, 0],
    ]
    s = _shooting(s0, omega)
    T = 2 * np.pi / omega
    sol = solve_ivp(
        _stop_rhs(omega),
        (0, T),
        s,
        method="DOP853",
        rtol=1e-13,
        atol=1e-15,
        dense_output=True,
        max_step=T / 2000,
    )
    t = np.linspace(0, T, 1001)
    x_ref, x_hb = sol.sol(t)[0], time_response(Z, omega * t)[:, 0]
    scale = np.abs(x_ref).max()
    assert np.abs(x_hb - x_ref).max() < 2e-4 * scale
    assert abs(np.abs(x_hb).max() - scale) < 2e-5 * scale


def _friction_period(s0, omega, damping=0.1, friction=0.2):
    """One forcing period of the sliding oscillator, restarted at each velocity reversal."""
    T, t, s = 2 * np.pi / omega, 0.0, np.array(s0, dtype=float)

    def reversal(t, y):
        return y[1]

    reversal.terminal = True
    while True:
        sign = 1.0 if s[1] >= 0 else -1.0

        def rhs(t, y, sign=sign):
            return [y[1], np.cos(omega * t) - damping * y[1] - y[0] - friction * sign]

        sol = solve_ivp(rhs, (t, T), s, method="DOP853", rtol=1e-13, atol=1e-15, events=reversal)
        if sol.status != 1:
            return sol.y[:, -1]
        t, s = sol.t_events[0][0], sol.y_events[0][0].copy()
        s[1] = -1e-14 * sign  # it slides on, the other way (it does not stick here)


@pytest.mark.parametrize("omega", [0.8, 1.5])
def test_friction_stability_against_the_time_domain_period_map(omega):
    # Hill's method takes friction's dF/dv as the delta at each reversal; the period map of
    # the event-located motion is the reference (measured agreement 5e-5 and 2e-4 at H = 31)
    hb = _friction(0.1, H=31)
    z, _ = hb.solve(omega)
    Z = hb.shape(z)
    D = hb.basis.derivative
    s = np.array(
        [time_response(Z, np.zeros(1))[0, 0], omega * time_response(D @ Z, np.zeros(1))[0, 0]]
    )
    h = 1e-6

    def jacobian(s):
        cols = [
            (_friction_period(s + h * e, omega) - _friction_period(s - h * e, omega)) / (2 * h)
            for e in np.eye(2)
        ]
        return np.column_stack(cols)

    for _ in range(3):  # shooting from the harmonic-balance state: converged in 3
        s = s - np.linalg.solve(jacobian(s) - np.eye(2), _friction_period(s, omega) - s)
    assert np.abs(_friction_period(s, omega) - s).max() < 1e-10
    reference = np.sort(np.abs(np.linalg.eigvals(jacobian(s))))
    hill = np.sort(np.abs(multipliers(floquet_exponents(hb, z, omega), omega)))
    np.testing.assert_allclose(hill, reference, rtol=1e-3)


def _stop_backbone(A):
    """Exact frequency [rad/s] of the free undamped motion of amplitude ``A`` (its maximum)
    against a one-sided stop: a contact arc at ``sqrt((k + k_c) / m)`` about the contact
    equilibrium, and a free arc at ``sqrt(k / m)`` through the rest of the period."""
    if A <= GAP:
        return np.sqrt(K / M)
    w_c, x_e = np.sqrt((K + K_C) / M), K_C * GAP / (K + K_C)
    t_c = np.arccos((GAP - x_e) / (A - x_e)) / w_c  # from the maximum to the gap
    v = (A - x_e) * w_c * np.sin(w_c * t_c)
    w_n = np.sqrt(K / M)
    R = np.hypot(GAP, v / w_n)
    return 2 * np.pi / (2 * t_c + (2 * np.pi - 2 * np.arccos(GAP / R)) / w_n)


def test_stop_backbone_against_the_exact_piecewise_linear_one():
    # measured: 1.2e-3 of the frequency at H = 15, 5e-5 at H = 31 (40 amplitudes to 4 m)
    force = NonlinearForces(1, (Stop(1, (0,), GAP, K_C, "positive"),))
    A = np.array([0.3, 0.8, 1.5, 3.0])
    b = backbone(LinearSystem.single(M, 0.0, K), force, A, harmonics=15)
    exact = np.array([_stop_backbone(a) for a in A])
    np.testing.assert_allclose(b.omega, exact, rtol=2e-3)
    assert b.omega[0] == pytest.approx(1.0, abs=1e-12)  # below the gap: linear

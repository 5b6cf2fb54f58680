"""Backbone curves: exact elliptic Duffing, its one-harmonic form, and harmonic balance."""

from __future__ import annotations

import numpy as np
import pytest
from hb_forces import Cubic, duffing
from scipy.integrate import solve_ivp

from springmass.nonlinear.backbone import (
    backbone,
    duffing_backbone,
    duffing_backbone_first_harmonic,
)
from springmass.nonlinear.harmonic_balance import NotConverged
from springmass.system import LinearSystem

m, k = 2.0, 3.0


@pytest.mark.parametrize("k3", [0.5, -0.2])
def test_exact_backbone_is_the_period_of_a_free_run(k3):
    # integrate x'' = -(k x + k3 x^3)/m from x = A, v = 0 to the first return of v to 0 from
    # below: half a period
    A = 1.5
    events = lambda t, y: y[1]  # noqa: E731
    events.direction = 1
    sol = solve_ivp(
        lambda t, y: [y[1], -(k * y[0] + k3 * y[0] ** 3) / m],
        (0, 100),
        [A, 0.0],
        events=events,
        rtol=1e-12,
        atol=1e-14,
    )
    period = 2 * sol.t_events[0][0]
    assert duffing_backbone(m, k, k3, A) == pytest.approx(2 * np.pi / period, rel=1e-10)


def test_exact_backbone_limits():
    assert duffing_backbone(m, k, 0.7, 1e-8) == pytest.approx(np.sqrt(k / m), rel=1e-14)
    with pytest.raises(ValueError, match=r"below sqrt\(k / \|k3\|\) = 3.87298 m"):
        duffing_backbone(m, k, -0.2, 4.0)


@pytest.mark.parametrize("k3", [0.5, -0.2])
def test_harmonic_balance_backbone_converges_to_the_exact_one(k3):
    A = np.linspace(0.05, 2.5, 30)
    one = backbone(LinearSystem.single(m, 0.3, k), duffing(k3), A, harmonics=1)
    np.testing.assert_allclose(one.omega, duffing_backbone_first_harmonic(m, k, k3, A), rtol=1e-12)
    errors = []
    for H in (3, 7, 11):
        b = backbone(LinearSystem.single(m, 0.3, k), duffing(k3), A, harmonics=H)
        np.testing.assert_allclose(b.peak[:, 0], A, rtol=1e-12)  # the amplitude is the peak
        errors.append(np.abs(b.omega / duffing_backbone(m, k, k3, A) - 1).max())
    assert errors[0] > 100 * errors[1] > 1e4 * errors[2]
    assert errors[2] < 1e-8


def test_two_dof_backbone_starts_at_the_linear_modes():
    S = LinearSystem(np.eye(2), np.zeros((2, 2)), [[2.0, -1.0], [-1.0, 2.0]])
    force = Cubic(0.4, [1.0, -1.0])  # a link: the in-phase mode 1 never stretches it
    small = backbone(S, force, [1e-6], mode=2, harmonics=5)
    assert small.omega[0] == pytest.approx(np.sqrt(3.0), rel=1e-10)
    first = backbone(S, force, np.linspace(0.1, 1.0, 10), mode=1, harmonics=5)
    np.testing.assert_allclose(first.omega, 1.0, rtol=1e-12)  # in phase: linear
    second = backbone(S, force, np.linspace(0.1, 1.0, 10), mode=2, harmonics=5)
    # antiphase: the link stretches by 2x, so each mass sees k + 4 k3 x^2... hardening
    assert np.all(np.diff(second.omega) > 0)
    # a single DOF equivalent: x1 = -x2 = x, m x'' + 3 k x ... k_eff = 3, k3_eff = 0.4 * 8 = 3.2
    exact = duffing_backbone(1.0, 3.0, 3.2, second.peak[:, 0])
    np.testing.assert_allclose(second.omega, exact, rtol=1e-4)


def test_backbone_input_errors():
    S = LinearSystem.single(m, 0.0, k)
    with pytest.raises(ValueError, match="`amplitudes` must be finite, > 0 and increasing"):
        backbone(S, duffing(0.5), [0.2, 0.1])
    with pytest.raises(ValueError, match=r"`mode` must be a whole number in 1..1"):
        backbone(S, duffing(0.5), [0.1], mode=2)
    with pytest.raises(NotConverged, match="amplitude 10 m"):
        backbone(S, duffing(-0.2), [0.5, 10.0])

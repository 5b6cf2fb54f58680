"""The closed forms of springmass.nonlinear.exact against their own defining properties and
against a tight scipy solve."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.special import ellipk

from springmass.nonlinear.exact import (
    coulomb_free,
    duffing_amplitude,
    duffing_free,
    duffing_parameters,
    duffing_period,
)

DUFFING = [  # m, k, k3, x0, v0
    (1.0, 1.0, 0.5, 1.0, 0.0),
    (2.0, 3.0, 1.5, 0.3, -1.2),
    (1.0, 0.0, 1.0, 1.0, 0.0),  # a pure cubic spring
    (1.0, 1.0, -0.2, 0.8, 0.3),  # softening
    (1.5, 2.0, -1.0, -0.5, -0.7),
]


def _tight(m, k, k3, x0, v0, t):
    def rhs(s, y):
        return [y[1], -(k * y[0] + k3 * y[0] ** 3) / m]

    sol = solve_ivp(rhs, (0, t[-1]), [x0, v0], "DOP853", t_eval=t, rtol=1e-13, atol=1e-15)
    return sol.y


@pytest.mark.parametrize("m, k, k3, x0, v0", DUFFING)
def test_duffing_matches_a_tight_solve(m, k, k3, x0, v0):
    t = np.linspace(0.0, 30.0, 301)
    x, v = duffing_free(m, k, k3, x0, v0, t)
    y = _tight(m, k, k3, x0, v0, t)
    np.testing.assert_allclose(x, y[0], rtol=0, atol=5e-11)
    np.testing.assert_allclose(v, y[1], rtol=0, atol=5e-11)


@pytest.mark.parametrize("m, k, k3, x0, v0", DUFFING)
def test_duffing_closed_form_properties(m, k, k3, x0, v0):
    A = duffing_amplitude(m, k, k3, x0, v0)
    T = duffing_period(m, k, k3, A)
    t = np.linspace(0.0, 3 * T, 1001)
    x, v = duffing_free(m, k, k3, x0, v0, t)
    # the initial state, the period, the amplitude and the energy, each to 1e-10
    assert abs(x[0] - x0) < 1e-12 and abs(v[0] - v0) < 1e-12
    xT, vT = duffing_free(m, k, k3, x0, v0, np.array([T, 2 * T]))
    np.testing.assert_allclose(xT, x0, atol=1e-10)
    np.testing.assert_allclose(vT, v0, atol=1e-10)
    energy = 0.5 * m * v**2 + 0.5 * k * x**2 + 0.25 * k3 * x**4
    np.testing.assert_allclose(energy, energy[0], rtol=1e-12, atol=1e-14)
    assert 0.5 * k * A**2 + 0.25 * k3 * A**4 == pytest.approx(energy[0], rel=1e-13)
    assert np.max(np.abs(x)) <= A * (1 + 1e-13)
    # the equation of motion: x'' from the closed-form velocity's central difference
    dt = 1e-5
    tc = t[1:-1:50]
    _, vp = duffing_free(m, k, k3, x0, v0, tc + dt)
    _, vm = duffing_free(m, k, k3, x0, v0, tc - dt)
    xc, _ = duffing_free(m, k, k3, x0, v0, tc)
    np.testing.assert_allclose(m * (vp - vm) / (2 * dt), -(k * xc + k3 * xc**3), atol=1e-8)


def test_duffing_parameters_as_the_issue_states():
    m, k, k3, A = 2.0, 3.0, 1.5, 0.7
    omega, p = duffing_parameters(m, k, k3, A)
    assert omega == pytest.approx(np.sqrt((k + k3 * A**2) / m), rel=1e-15)
    assert p == pytest.approx(k3 * A**2 / (2 * (k + k3 * A**2)), rel=1e-15)
    assert duffing_period(m, k, k3, A) == pytest.approx(4 * ellipk(p) / omega, rel=1e-15)
    # small amplitude: the linear period, hardening shorter and softening longer
    linear = 2 * np.pi * np.sqrt(m / k)
    assert duffing_period(m, k, k3, 1e-6) == pytest.approx(linear, rel=1e-11)
    assert duffing_period(m, k, k3, 1.0) < linear < duffing_period(m, k, -k3, 1.0)


def test_softening_beyond_the_well_is_refused():
    with pytest.raises(ValueError, match="the motion escapes"):
        duffing_amplitude(1.0, 1.0, -1.0, 1.0, 0.0)  # E = 1/4 = k^2 / (4 |k3|)


@pytest.mark.parametrize(
    "m, k, F, x0, v0",
    [(1.0, 1.0, 0.1, 1.0, 0.0), (1.0, 4.0, 0.3, -1.0, 2.0), (2.0, 1.0, 0.2, 0.0, 1.0)],
)
def test_coulomb_decays_linearly_and_rests_within_F_over_k(m, k, F, x0, v0):
    from scipy.optimize import brentq

    omega = np.sqrt(k / m)
    t = np.linspace(0.0, 60.0, 60001)
    x, v = coulomb_free(m, k, F, x0, v0, t)
    assert abs(x[0] - x0) < 1e-14 and abs(v[0] - v0) < 1e-14
    # the first turning point (v = 0), then one every half period pi / omega
    j = int(np.flatnonzero(v[1:] * v[:-1] <= 0)[0])
    t1 = brentq(lambda s: coulomb_free(m, k, F, x0, v0, np.array([s]))[1][0] + 0.0, t[j], t[j + 1])
    x1 = coulomb_free(m, k, F, x0, v0, np.array([t1]))[0][0]
    swings = int(np.ceil((abs(x1) - F / k) / (2 * F / k)))
    turns = t1 + np.arange(swings + 1) * np.pi / omega
    peaks, speeds = coulomb_free(m, k, F, x0, v0, turns)
    np.testing.assert_allclose(speeds, 0.0, atol=1e-10)
    # each half swing about -sign(v) F/k: x_{j+1} = -(x_j - 2 sign(x_j) F/k), so the
    # turning points shrink by 2F/k and alternate (the last may stay on its side)
    expected = -(peaks[:-1] - 2 * np.sign(peaks[:-1]) * F / k)
    np.testing.assert_allclose(peaks[1:], expected, rtol=0, atol=1e-10)
    assert abs(peaks[-1]) <= F / k < abs(peaks[-2])
    assert abs(x[-1]) <= F / k and v[-1] == 0.0
    # the equation of motion inside each half swing: m x'' + k x + F sign(v) = 0
    same = (np.sign(v[:-2]) == np.sign(v[1:-1])) & (np.sign(v[2:]) == np.sign(v[1:-1]))
    moving = np.flatnonzero(same & (v[1:-1] != 0)) + 1  # stencils inside one half swing
    acc = (x[moving + 1] - 2 * x[moving] + x[moving - 1]) / (t[1] - t[0]) ** 2
    np.testing.assert_allclose(m * acc, -(k * x[moving] + F * np.sign(v[moving])), atol=1e-5)


def test_coulomb_at_rest_inside_the_dead_band_stays():
    x, v = coulomb_free(1.0, 1.0, 0.2, 0.15, 0.0, np.linspace(0, 10, 11))
    assert np.all(x == 0.15) and np.all(v == 0.0)

"""The ``exact`` integrator against hand-derived closed forms (1e-10 relative to amplitude)."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.simulation import integrate
from springmass.system import HarmonicForce, LinearSystem

SQRT2 = np.sqrt(2.0)


def _forced_damped(x0):
    # x'' + 3x' + 2x = cos t: x_p = 0.3 sin t + 0.1 cos t; x = A e^-t + B e^-2t + x_p with
    # x(0) = x0 and x'(0) = 0 giving A + B = x0 - 0.1 and A + 2B = 0.3.
    B = 0.4 - x0
    A = 2 * x0 - 0.5
    return lambda t: A * np.exp(-t) + B * np.exp(-2 * t) + 0.3 * np.sin(t) + 0.1 * np.cos(t)


def _undamped_from_rest(w):
    # x'' + x = cos(w t), x(0) = x'(0) = 0: x = (cos wt - cos t) / (1 - w^2)
    return lambda t: (np.cos(w * t) - np.cos(t)) / (1 - w * w)


CASES = {
    # name: (m, c, k, force amplitude, omega, x0, v0, duration, closed form)
    "underdamped": (
        1,
        0.2,
        1.01,
        None,
        None,
        1.0,
        0.0,
        50.0,
        lambda t: np.exp(-0.1 * t) * (np.cos(t) + 0.1 * np.sin(t)),
    ),
    "critically-damped": (1, 2, 1, None, None, 1.0, 0.0, 12.0, lambda t: (1 + t) * np.exp(-t)),
    "overdamped": (1, 3, 2, None, None, 1.0, 0.0, 12.0, lambda t: 2 * np.exp(-t) - np.exp(-2 * t)),
    "forced-damped x0=1": (1, 3, 2, 1.0, 1.0, 1.0, 0.0, 20.0, _forced_damped(1.0)),
    "forced-damped x0=-2": (1, 3, 2, 1.0, 1.0, -2.0, 0.0, 20.0, _forced_damped(-2.0)),
    "forced-damped x0=-5": (1, 3, 2, 1.0, 1.0, -5.0, 0.0, 20.0, _forced_damped(-5.0)),
    "forced-damped x0=5": (1, 3, 2, 1.0, 1.0, 5.0, 0.0, 20.0, _forced_damped(5.0)),
    "ratio-1.5": (1, 0, 1, 1.0, 1.5, 0.0, 0.0, 60.0, _undamped_from_rest(1.5)),
    "quasi-periodic": (1, 0, 1, 1.0, SQRT2, 0.0, 0.0, 150.0, _undamped_from_rest(SQRT2)),
    "beats": (1, 0, 1, 1.0, 0.9, 0.0, 0.0, 150.0, _undamped_from_rest(0.9)),
    "resonance": (1, 0, 1, 1.0, 1.0, 0.0, 0.0, 150.0, lambda t: t * np.sin(t) / 2),
    "free mass": (2, 0, 0, None, None, 1.0, 0.5, 10.0, lambda t: 1.0 + 0.5 * t),
    "free mass, damped": (
        2,
        1,
        0,
        None,
        None,
        0.0,
        1.0,
        10.0,
        lambda t: 2.0 * (1 - np.exp(-0.5 * t)),
    ),
}


@pytest.mark.parametrize("name", CASES)
def test_exact_matches_closed_form(name):
    m, c, k, amplitude, omega, x0, v0, duration, closed = CASES[name]
    force = None if amplitude is None else HarmonicForce([amplitude], omega)
    ts = integrate(LinearSystem.single(m, c, k), force, [[x0]], [[v0]], duration, 0.01, "exact")
    expected = closed(ts.t)
    scale = np.max(np.abs(expected))
    np.testing.assert_allclose(ts.x[0, :, 0], expected, rtol=0, atol=1e-10 * scale)
    assert ts.max_error == 0.0


def test_exact_velocity_at_resonance():
    # x = t sin(t) / 2  =>  v = (sin t + t cos t) / 2
    force = HarmonicForce([1.0], 1.0)
    ts = integrate(LinearSystem.single(1, 0, 1), force, [[0.0]], [[0.0]], 100.0, 0.01, "exact")
    expected = (np.sin(ts.t) + ts.t * np.cos(ts.t)) / 2
    np.testing.assert_allclose(ts.v[0, :, 0], expected, rtol=0, atol=1e-10 * 50)


def test_exact_with_phase_and_mass():
    # m x'' + k x = F cos(w t + p) from rest, m = 2, k = 8 (omega_n = 2), w = 1, p = 0.7:
    # x_p = F cos(wt + p) / (k - m w^2); homogeneous part fixes x(0) = v(0) = 0.
    m, k, F, w, p = 2.0, 8.0, 3.0, 1.0, 0.7
    wn = 2.0
    a = F / (k - m * w * w)
    ts = integrate(
        LinearSystem.single(m, 0, k),
        HarmonicForce([F], w, p),
        [[0.0]],
        [[0.0]],
        30.0,
        0.01,
        "exact",
    )
    t = ts.t
    expected = (
        a * np.cos(w * t + p)
        - a * np.cos(p) * np.cos(wn * t)
        + a * w * np.sin(p) / wn * np.sin(wn * t)
    )
    scale = np.max(np.abs(expected))
    np.testing.assert_allclose(ts.x[0, :, 0], expected, rtol=0, atol=1e-10 * scale)


def test_exact_two_dof_matches_per_point_matrix_exponential(paper_two_dof):
    import scipy.linalg

    from springmass.integrators.exact import generator

    force = HarmonicForce([2.0, 1.0], 0.5)
    ts = integrate(paper_two_dof, force, [[0.1, -0.2]], [[0.0, 0.3]], 40.0, 0.05, "exact")
    G = generator(paper_two_dof, force)
    Y0 = np.array([0.1, -0.2, 0.0, 0.3, 1.0, 0.0])
    for k in (0, 1, 7, 100, 513, 800):
        Y = scipy.linalg.expm(ts.t[k] * G) @ Y0
        np.testing.assert_allclose(ts.x[0, k], Y[:2], rtol=0, atol=1e-12)
        np.testing.assert_allclose(ts.v[0, k], Y[2:4], rtol=0, atol=1e-12)

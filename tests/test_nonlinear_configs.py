"""The lessons of the shipped nonlinear configs (issue 14), each from its own run."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from springmass.app.run import simulate
from springmass.integrators import get_method
from springmass.nonlinear import CubicSpring, NonlinearForces
from springmass.nonlinear.exact import duffing_amplitude, duffing_period
from springmass.nonlinear.poincare import distinct_points
from springmass.output.nonlinear import free_periods
from springmass.scenario import load_scenario
from springmass.simulation import initial_value_problem, integrate
from springmass.system import HarmonicForce, LinearSystem

CONFIGS = Path(__file__).parent.parent / "configs"


def _crossings(t: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Times [s] of the downward zero crossings of ``x``, by linear interpolation."""
    i = np.flatnonzero((x[:-1] > 0) & (x[1:] <= 0))
    return t[i] + (t[i + 1] - t[i]) * x[i] / (x[i] - x[i + 1])


def _peaks(t, x):
    i = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:]) & (x[1:-1] > 0)) + 1
    return t[i], x[i]


def test_duffing_free_period_shortens_with_amplitude_as_the_exact_one():
    ts = simulate(load_scenario(CONFIGS / "duffing-free.yaml"))
    assert ts.reference_kind == "exact"
    exact = free_periods(ts)
    assert exact == sorted(exact, reverse=True)  # hardening: larger swings, shorter periods
    for i, (x0, T) in enumerate(zip((0.5, 1.5, 3.0), exact)):
        assert T == pytest.approx(duffing_period(1.0, 1.0, 1.0, duffing_amplitude(1, 1, 1, x0, 0)))
        measured = np.diff(_crossings(ts.t, ts.x[i, :, 0])).mean()
        assert measured == pytest.approx(T, rel=1e-5)  # rk4's own period, from its crossings
    assert exact[0] < 2 * np.pi  # even the smallest swing is faster than the linear spring


def test_friction_decays_along_a_line_and_viscous_along_an_exponential():
    ts = simulate(load_scenario(CONFIGS / "friction-decay.yaml"))
    k, F = 39.47842, 1.0
    _t1, p1 = _peaks(ts.t, ts.x[0, :, 0])
    _t2, p2 = _peaks(ts.t, ts.x[0, :, 1])
    moving = p1 > F / k
    steps = -np.diff(p1[moving])
    np.testing.assert_allclose(steps, 4 * F / k, rtol=1e-3)  # the same loss every cycle
    ratios = p2[1:] / p2[:-1]
    np.testing.assert_allclose(ratios, ratios[0], rtol=1e-3)  # the same fraction every cycle
    assert ratios[0] == pytest.approx(0.9, abs=0.005)  # as the first cycle of friction
    assert steps.std() / steps.mean() < 1e-3 and np.diff(np.log(p2)).std() < 1e-3
    # friction stops for good inside |x| <= F/k, in finite time; viscous never does
    assert np.all(np.abs(ts.x_exact[0, ts.t > 10.5, 0]) <= F / k)
    assert np.all(ts.v_exact[0, ts.t > 10.5, 0] == 0.0)
    assert np.max(np.abs(ts.x[0, ts.t > 10.5, 1])) > 0.3


def test_impact_oscillator_is_capped_by_its_stop():
    scenario = load_scenario(CONFIGS / "impact-oscillator.yaml")
    ts = simulate(scenario)
    gap, kc = 0.5, 100.0
    top = float(np.max(ts.x_exact))
    assert gap < top < gap + 0.1  # it reaches the stop and barely enters it
    assert np.min(ts.x_exact) < -gap  # the free side swings further
    # without the stop the same forcing at resonance grows past 3 m in the same time
    linear = integrate(ts.system, ts.force, [0.0], [0.0], 150.0, 0.05, "exact")
    assert np.max(linear.x) > 3.0
    # the contact force at the deepest point: kc (x - gap), its onsets located exactly
    assert kc * (top - gap) < 10 * 0.1 * 100  # far below a rigid wall's impulse scale
    assert ts.max_error < 1e-2  # rk4 across the kinks, beside the event-located reference


def _ueda_section(amplitude: float) -> tuple[int, int]:
    system = LinearSystem(np.eye(1), 0.05 * np.eye(1), np.zeros((1, 1)))
    nl = NonlinearForces(1, (CubicSpring(1, (0,), 1.0),))
    period, per = 2 * np.pi, 100
    force = HarmonicForce(np.array([amplitude]), 1.0)
    problem, _ = initial_value_problem(system, force, [0.0], [0.0], 130 * period, period / per, nl)
    y = (
        get_method("rk4")
        .integrate(problem, rtol=1e-9, atol=1e-12, max_evaluations=1, engine="loop")
        .states
    )
    points = y[:, 100 * per :: per, 0]  # periods 100..130, after the transient
    return distinct_points(points[0][:, None], points[1][:, None]), points.shape[1]


def test_poincare_sections_tell_period_one_three_and_chaos_apart():
    # x'' + 0.05 x' + x^3 = B cos t: period 1 at B = 1, a period-3 subharmonic at B = 6,
    # chaos at Ueda's B = 7.5 (31 points, none alike); the shipped ueda-chaos run's own
    # section is checked on the batch run (test_shipped_configs)
    assert _ueda_section(1.0) == (1, 31)
    assert _ueda_section(6.0) == (3, 31)
    assert _ueda_section(7.5) == (31, 31)

"""The Poincaré section: its samples, its refusals, and how distinct points are counted."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.nonlinear.poincare import distinct_points, poincare_section
from springmass.simulation import integrate
from springmass.system import HarmonicForce, LinearSystem

SYSTEM = LinearSystem(np.eye(1), 0.5 * np.eye(1), np.eye(1))
FORCE = HarmonicForce(np.array([1.0]), 2.0)  # period pi s


def _run(step: float, periods: int = 40):
    return integrate(SYSTEM, FORCE, [1.0], [0.0], periods * np.pi, step, "exact")


def test_section_samples_once_per_period_after_the_transient():
    ts = _run(np.pi / 20)
    sec = poincare_section(ts, np.pi, 30)
    np.testing.assert_array_equal(sec.index, np.arange(31, 41))
    np.testing.assert_allclose(sec.t, sec.index * np.pi, rtol=1e-13)
    np.testing.assert_array_equal(sec.x, ts.x[:, sec.index * 20])
    # a damped linear response settles on its period-1 steady state: one point
    assert distinct_points(sec.x[0], sec.v[0]) == 1
    # the transient, sampled from the start, is not
    early = poincare_section(ts, np.pi, 0)
    assert distinct_points(early.x[0], early.v[0]) > 5


def test_section_refusals():
    ts = _run(0.1)
    with pytest.raises(ValueError, match="must divide the period"):
        poincare_section(ts, np.pi, 0)
    with pytest.raises(ValueError, match="leaves no period"):
        poincare_section(_run(np.pi / 20), np.pi, 40)


def test_distinct_points_counts_clusters_and_skips_nan():
    x = np.array([[1.0], [1.0 + 1e-9], [2.0], [np.nan], [3.0], [2.0 - 1e-9]])
    v = np.zeros_like(x)
    assert distinct_points(x, v) == 3
    assert distinct_points(x[:0], v[:0]) == 0

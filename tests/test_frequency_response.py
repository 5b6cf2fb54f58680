"""The nonlinear frequency response: the result object, its stability runs and turning points."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hb_forces import Cubic, duffing

from springmass.nonlinear.continuation import Settings
from springmass.nonlinear.frequency_response import frequency_response
from springmass.system import LinearSystem


@pytest.fixture(scope="module")
def s_curve():
    return frequency_response(LinearSystem.single(1.0, 0.1, 1.0), duffing(0.5), [0.3], 0.5, 2.5)


def test_result_shapes_and_units(s_curve):
    r = s_curve
    k = len(r.omega)
    assert r.coefficients.shape == (k, 15, 1) and r.amplitude.shape == (k, 8, 1)
    assert r.peak.shape == (k, 1) and r.exponents.shape == (k, 2) and r.stable.shape == (k,)
    assert r.harmonics == 7 and r.samples == 64 and r.complete
    np.testing.assert_allclose(
        r.amplitude[:, 1, 0], np.hypot(r.coefficients[:, 1, 0], r.coefficients[:, 2, 0])
    )
    assert np.all(r.peak[:, 0] >= r.amplitude[:, 1, 0] * (1 - 1e-3))


def test_turning_points_say_which_sweep_jumps_there(s_curve):
    jump_down, jump_up = s_curve.turning_points
    # hardening: a sweep up follows the resonant branch to the higher fold
    assert jump_down.sweep == 1 and jump_up.sweep == -1
    assert jump_down.omega > jump_up.omega
    assert s_curve.jump_frequencies == (jump_down.omega, jump_up.omega)
    # the fold sits between its two neighbours in amplitude
    for p in s_curve.turning_points:
        a = s_curve.amplitude[p.index : p.index + 2, 1, 0]
        assert min(a) - 1e-12 <= p.amplitude[1, 0] <= max(a) + 1e-12
        assert s_curve.omega[p.index : p.index + 2].max() <= p.omega + 1e-12 or (
            s_curve.omega[p.index : p.index + 2].min() >= p.omega - 1e-12
        )


def test_segments_split_the_curve_at_stability_changes(s_curve):
    runs = s_curve.segments()
    assert [r[2] for r in runs] == [True, False, True]
    assert runs[0][0] == 0 and runs[-1][1] == len(s_curve.omega)
    assert all(a[1] - 1 == b[0] for a, b in itertools.pairwise(runs))


def test_multipliers_inside_the_unit_circle_on_stable_points(s_curve):
    mu = np.abs(s_curve.multipliers)
    assert np.all(mu[s_curve.stable].max(axis=1) < 1)
    assert np.all(mu[~s_curve.stable].max(axis=1) > 1)


def test_two_dof_response_is_complete():
    S = LinearSystem([[1.0, 0], [0, 1.0]], [[0.06, -0.02], [-0.02, 0.04]], [[2.0, -1.0], [-1, 1]])
    r = frequency_response(
        S,
        Cubic(0.5, [1.0, 0.0]),
        [0.08, 0.0],
        0.3,
        2.5,
        harmonics=5,
        settings=Settings(max_points=1000),
    )
    assert r.complete and r.amplitude.shape[1:] == (6, 2)
    assert all(p.sweep in (-1, 0, 1) for p in r.turning_points)

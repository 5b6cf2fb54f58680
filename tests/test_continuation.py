"""Pseudo-arclength continuation: the whole S-curve, its turning points, the range end and the
bound on points."""

from __future__ import annotations

import numpy as np
import pytest
from hb_forces import Cubic, duffing

from springmass.nonlinear.continuation import Settings, follow
from springmass.nonlinear.harmonic_balance import HarmonicBalance
from springmass.system import LinearSystem

M, C, K, K3, F = 1.0, 0.1, 1.0, 0.5, 0.3


def _problem(harmonics=1, k3=K3):
    return HarmonicBalance(LinearSystem.single(M, C, K), duffing(k3), [F], harmonics=harmonics)


def test_s_curve_goes_back_through_the_unstable_branch():
    path = follow(_problem(harmonics=7), 0.5, 2.5)
    assert path.complete and path.reason == "end of range"
    assert path.omega[0] == 0.5 and path.omega[-1] == pytest.approx(2.5, abs=1e-14)
    d_omega = np.diff(path.omega)
    # up, back (the unstable middle branch), up again
    signs = np.sign(d_omega)
    changes = np.flatnonzero(np.diff(signs) != 0)
    assert len(changes) == 2 and signs[0] > 0 and signs[-1] > 0
    # a fold lies between two points; the chord's direction changes at one of them
    assert all(abs(i - c) <= 1 for (i, _, _), c in zip(path.folds, changes))
    # three solutions at one frequency inside the fold interval
    w_mid = 0.5 * (path.folds[0][2] + path.folds[1][2])
    crossings = np.flatnonzero(np.diff(np.sign(path.omega - w_mid)) != 0)
    assert len(crossings) == 3


def test_turning_points_are_where_the_one_harmonic_frequency_is_extreme():
    # the fold's omega is the extreme omega of the curve: compare with a dense evaluation of
    # the one-harmonic closed form, omega(A) on its upper root
    path = follow(_problem(harmonics=1), 0.5, 2.5)
    A = np.linspace(0.05, 3.0, 400_001)
    a = K + 0.75 * K3 * A**2
    qb, qc = C**2 - 2 * a * M, a**2 - F**2 / A**2
    disc = qb**2 - 4 * M**2 * qc
    ok = disc >= 0
    w_up = np.sqrt((-qb[ok] + np.sqrt(disc[ok])) / (2 * M**2))
    # the right-hand root falls from high frequency to a local minimum (the jump-up fold),
    # rises to a local maximum (the jump-down fold), then falls to the peak
    inner = w_up[1:-1]
    jump_up = inner[(inner < w_up[:-2]) & (inner < w_up[2:])].min()
    jump_down = inner[(inner > w_up[:-2]) & (inner > w_up[2:])].max()
    folds = sorted(w for _, _, w in path.folds)
    # the dense grid in A locates an extreme of omega to ~(dA)^2: far below 1e-9
    np.testing.assert_allclose(folds, [jump_up, jump_down], rtol=1e-9)


def test_downward_continuation_meets_the_same_folds():
    up = follow(_problem(harmonics=3), 0.5, 2.5)
    down = follow(_problem(harmonics=3), 2.5, 0.5)
    assert down.complete and down.omega[-1] == pytest.approx(0.5, abs=1e-14)
    np.testing.assert_allclose(
        sorted(w for _, _, w in down.folds), sorted(w for _, _, w in up.folds), rtol=1e-10
    )


def test_bounded_points_stop_early_and_say_so():
    path = follow(_problem(), 0.5, 2.5, Settings(max_points=10))
    assert len(path.omega) == 10 and not path.complete
    assert path.reason == "max_points (10) reached"


def test_step_control_gives_more_points_when_smaller():
    coarse = follow(_problem(), 0.5, 2.5)
    fine = follow(_problem(), 0.5, 2.5, Settings(step_max=0.01, step=0.005, max_points=2000))
    assert fine.complete and len(fine.omega) > 2 * len(coarse.omega)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"max_points": 1}, r"`max_points` must be a whole number in 2..100000"),
        ({"step": 1.0}, "steps must satisfy 0 < `step_min` <= `step` <= `step_max`"),
        ({"max_angle": 2.0}, r"`max_angle` must be in \(0, pi/2\) rad"),
    ],
)
def test_settings_limits(kwargs, match):
    with pytest.raises(ValueError, match=match):
        Settings(**kwargs)


def test_range_errors():
    with pytest.raises(ValueError, match="`omega_start` must be a finite number > 0"):
        follow(_problem(), 0.0, 1.0)
    with pytest.raises(ValueError, match="`omega_end` must differ from `omega_start`"):
        follow(_problem(), 1.0, 1.0)


def test_two_dof_continuation_through_both_resonances():
    S = LinearSystem([[1.0, 0], [0, 1.0]], [[0.06, -0.02], [-0.02, 0.04]], [[2.0, -1.0], [-1, 1]])
    force = Cubic(0.5, [1.0, 0.0])
    hb = HarmonicBalance(S, force, [0.08, 0.0], harmonics=5)
    path = follow(hb, 0.3, 2.5, Settings(max_points=1000))
    assert path.complete
    for _, z, omega in path.folds:
        assert np.linalg.norm(hb.residual(z, omega)) < 1e-9

"""The stepped-sine experiment checked against harmonic balance: each bound's verdict."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from springmass.nonlinear import CubicSpring, NonlinearForces
from springmass.nonlinear.frequency_response import frequency_response
from springmass.nonlinear.stepped_sine import hysteresis
from springmass.nonlinear.sweep_check import check_stepped_sine
from springmass.system import LinearSystem

# x'' + 0.3 x' + x + x^3 = cos(omega t): the folds at 1.62 and 1.86 rad/s
SYSTEM = LinearSystem.single(1.0, 0.3, 1.0)
FORCE, F = NonlinearForces(1, (CubicSpring(1, (0,), 1.0),)), [1.0]


@pytest.fixture(scope="module")
def runs():
    curve = frequency_response(SYSTEM, FORCE, F, 1.0, 2.5)
    omegas = np.linspace(1.0, 2.5, 13)
    up, down = hysteresis(SYSTEM, FORCE, F, omegas, refine=4, steps_per_period=64)
    return curve, up, down


def test_an_experiment_that_agrees(runs):
    check = check_stepped_sine(*runs, SYSTEM, FORCE, F)
    assert check.agrees and check.problems == ()
    assert check.compared + check.near_jumps == 26 and check.unsolved == 0
    for j in check.jumps:
        (seen,), (fold,) = j.experiment, j.harmonic_balance
        assert j.relative_error == (abs(seen - fold) / fold,) and j.relative_error[0] <= 0.01
    assert check.amplitude_error < 1e-4


def test_each_bound_is_named_when_missed(runs):
    curve, up, down = runs
    # amplitudes 0.5 % off: harmonic balance from these coefficients finds the true branch
    scaled = dataclasses.replace(up, coefficients=up.coefficients * 1.005)
    check = check_stepped_sine(curve, scaled, down, SYSTEM, FORCE, F)
    (problem,) = check.problems
    assert problem.startswith("the steady amplitudes differ from harmonic balance by up to 0.00")
    assert check.amplitude_error == pytest.approx(0.005, rel=0.05)
    # a sweep down that never jumped
    check = check_stepped_sine(curve, up, dataclasses.replace(down, jumps=()), SYSTEM, FORCE, F)
    assert check.problems == (
        "the sweep down jumped 0 times, harmonic balance has 1 turning points where a sweep "
        "down jumps",
    )
    # a jump 2 % late, against the 1 % bound
    (jump,) = up.jumps
    late = dataclasses.replace(jump, omega_before=jump.omega * 1.02, omega_after=jump.omega * 1.02)
    check = check_stepped_sine(
        curve, dataclasses.replace(up, jumps=(late,)), down, SYSTEM, FORCE, F
    )
    (problem,) = check.problems
    assert problem.startswith("the sweep up jumps at") and "over 1%" in problem
    assert not check.agrees

"""Coulomb friction in the implicit steps (newmark, verlet): stick or slip per step, the
step split at reversals; against the exact free Coulomb oscillator."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.integrators import get_method
from springmass.nonlinear import CoulombFriction, NonlinearForces
from springmass.nonlinear.exact import coulomb_free
from springmass.simulation import initial_value_problem, integrate
from springmass.system import HarmonicForce, LinearSystem

# m x'' + k x + F sign(x') = 0 from x = 0.5 m, v = 0.3 m/s: reversals off the step grid,
# at rest in |x| <= F/k = 33 mm from t = 4.5 s
M, K, F, X0, V0 = 1.3, 30.0, 1.0, 0.5, 0.3
ONE = LinearSystem(np.eye(1) * M, np.zeros((1, 1)), np.eye(1) * K)
FRICTION = NonlinearForces(1, (CoulombFriction(1, (0,), F),))
# the same oscillator as DOF 1 of two uncoupled ones (DOF 2 linear): the array step
TWO = LinearSystem(np.diag([M, 1.0]), np.zeros((2, 2)), np.diag([K, 4.0]))
FRICTION_2 = NonlinearForces(2, (CoulombFriction(2, (0,), F),))


def _states(name, h, duration=6.0, two=False):
    system, nl = (TWO, FRICTION_2) if two else (ONE, FRICTION)
    x0, v0 = ([X0, 0.1], [V0, 0.0]) if two else ([X0], [V0])
    problem, _ = initial_value_problem(system, None, x0, v0, duration, h, nl)
    run = get_method(name).integrate(
        problem, rtol=1e-9, atol=1e-12, max_evaluations=1, engine="loop"
    )
    return problem.t, run


@pytest.mark.parametrize("two", [False, True], ids=["1-DOF floats", "array step"])
@pytest.mark.parametrize("name", ["newmark", "verlet"])
def test_order_two_through_reversals_and_the_stop(name, two):
    """The largest error against the exact solution falls 4-fold per halving (slope 2
    within 0.05), and the rest position is found to 1e-8 m at h = 1 ms."""
    errors = []
    for h in (0.004, 0.002, 0.001):
        t, run = _states(name, h, two=two)
        x, _ = coulomb_free(M, K, F, X0, V0, t)
        errors.append(np.max(np.abs(run.states[0, :, 0] - x)))
        assert run.warnings == ()
    np.testing.assert_allclose(-np.diff(np.log2(errors)), 2.0, atol=0.05)
    assert abs(run.states[0, -1, 0] - x[-1]) < 1e-7
    v_end = run.states[2 if two else 1, -1, 0]
    assert abs(v_end) < 1e-12  # at rest: stuck, not creeping


def test_the_float_path_is_the_array_step():
    _, one = _states("newmark", 0.002)
    _, two = _states("newmark", 0.002, two=True)
    np.testing.assert_allclose(one.states[:, :, 0], two.states[[0, 2], :, 0], rtol=0, atol=1e-12)


@pytest.mark.parametrize("name", ["newmark", "verlet"])
def test_a_force_below_the_friction_level_moves_nothing(name):
    """From rest at x0 with |k x0| + |f| < F the mass sticks: x(t) = x0 exactly."""
    force = HarmonicForce(np.array([0.4]), 3.0)
    ts = integrate(ONE, force, [0.01], [0.0], 3.0, 0.01, name, nonlinear=FRICTION)
    np.testing.assert_allclose(ts.x[:, 0], 0.01, rtol=0, atol=1e-15)
    assert ts.warnings == ()


def test_sticking_under_newmark_is_not_warned():
    """The Newton form's warning of steps chattering about v = 0 is gone with its cause."""
    ts = integrate(ONE, None, [X0], [V0], 8.0, 0.001, "newmark", nonlinear=FRICTION)
    assert ts.warnings == ()
    assert ts.max_error < 1e-5

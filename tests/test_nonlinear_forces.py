"""The force elements: values by hand, Jacobians against central differences, validation."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.nonlinear import (
    CoulombFriction,
    CubicSpring,
    NonlinearForces,
    QuadraticDamping,
    Stop,
)

X = np.array([[0.3, 0.05], [0.0, 0.2], [-0.4, -0.25]])
V = np.array([[1.0, -1.0], [0.0, 2.0], [0.5, -0.2]])


def test_values_by_hand():
    cubic = CubicSpring(2, (0, 1), 2.0)  # k3 (x1 - x2)^3 on 1, the opposite on 2
    d = X[:, 0] - X[:, 1]
    np.testing.assert_allclose(cubic.force(X, V), np.column_stack((2 * d**3, -2 * d**3)))
    quad = QuadraticDamping(2, (1,), 0.5)
    np.testing.assert_allclose(quad.force(X, V)[:, 1], 0.5 * V[:, 1] * np.abs(V[:, 1]))
    friction = CoulombFriction(2, (0,), 0.3)
    np.testing.assert_allclose(friction.force(X, V)[:, 0], [0.3, 0.0, 0.3])  # 0 at v = 0
    stop = Stop(2, (1,), 0.1, 100.0)  # both sides: 100 (0.2 - 0.1) and 100 (-0.25 + 0.1)
    np.testing.assert_allclose(stop.force(X, V)[:, 1], [0.0, 10.0, -15.0], atol=1e-12)
    one_sided = Stop(2, (1,), 0.1, 100.0, side="positive")
    np.testing.assert_allclose(one_sided.force(X, V)[:, 1], [0.0, 10.0, 0.0], atol=1e-12)


def _all() -> NonlinearForces:
    return NonlinearForces(
        2,
        (
            CubicSpring(2, (0, 1), 2.0),
            CubicSpring(2, (0,), -0.7),
            QuadraticDamping(2, (0,), 0.5),
            CoulombFriction(2, (1,), 0.3),
            Stop(2, (1,), 0.1, 100.0, "negative"),
        ),
    )


def test_jacobians_match_central_differences():
    forces, e = _all(), 1e-6
    dx, dv = forces.jacobian(X, V)
    assert dx.shape == dv.shape == (3, 2, 2)
    for i in range(2):
        step = np.zeros(2)
        step[i] = e
        # away from kinks (no stop at its gap, no velocity at 0 except where friction is 0)
        fd_x = (forces.force(X + step, V) - forces.force(X - step, V)) / (2 * e)
        np.testing.assert_allclose(dx[..., i], fd_x, rtol=1e-8, atol=1e-6)
        fd_v = (forces.force(X, V + step) - forces.force(X, V - step)) / (2 * e)
        moving = V[:, 1] != 0  # friction's force jumps at v = 0
        np.testing.assert_allclose(dv[moving, :, i], fd_v[moving], rtol=1e-8, atol=1e-6)


def test_potential_is_the_conservative_force():
    forces, e = _all(), 1e-6
    conservative = NonlinearForces(2, forces.of_type(CubicSpring) + forces.of_type(Stop))
    for i in range(2):
        step = np.zeros(2)
        step[i] = e
        slope = (forces.potential(X + step) - forces.potential(X - step)) / (2 * e)
        np.testing.assert_allclose(slope, conservative.force(X, V)[:, i], rtol=1e-8, atol=1e-9)


def test_friction_jacobian_is_zero_and_smoothness():
    forces = _all()
    assert not forces.smooth
    assert NonlinearForces(2, forces.of_type(CubicSpring)).smooth
    _, dv = CoulombFriction(2, (1,), 0.3).jacobian(X, V)
    assert not dv.any()


@pytest.mark.parametrize(
    "build, match",
    [
        (lambda: QuadraticDamping(1, (0,), -1.0), "`coefficient` must be >= 0"),
        (lambda: CoulombFriction(1, (0,), 0.0), "`force` must be a finite number > 0"),
        (lambda: Stop(1, (0,), -0.1, 1.0), "`gap` must be >= 0"),
        (lambda: Stop(1, (0,), 0.1, 1.0, "up"), "`side` must be one of both, positive"),
        (lambda: CubicSpring(2, (0, 0), 1.0), "two different DOFs"),
        (lambda: CubicSpring(2, (2,), 1.0), r"DOF indices in 0..1"),
        (lambda: CubicSpring(1, (0,), float("nan")), "must be a finite number"),
        (lambda: NonlinearForces(2, (CubicSpring(1, (0,), 1.0),)), "must act on 2 DOF"),
    ],
)
def test_invalid_elements(build, match):
    with pytest.raises(ValueError, match=match):
        build()

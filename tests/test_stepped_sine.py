"""The time-domain stepped sine shows the hysteresis that harmonic balance predicts."""

from __future__ import annotations

import numpy as np
import pytest
from hb_forces import duffing

from springmass.nonlinear import CubicSpring, NonlinearForces
from springmass.nonlinear.frequency_response import frequency_response
from springmass.nonlinear.harmonic_balance import HarmonicBalance
from springmass.nonlinear.stepped_sine import hysteresis, stepped_sine
from springmass.system import LinearSystem

# zeta = 0.15 keeps the transients short; F = 1 still opens a wide hysteresis (1.62..1.86 rad/s)
SYSTEM = LinearSystem.single(1.0, 0.3, 1.0)
FORCE, F = duffing(1.0), [1.0]


def cubic(k3: float, n: int = 1) -> NonlinearForces:
    """The package's own elements (the float engine steps their float forms)."""
    return NonlinearForces(n, (CubicSpring(n, (0,), k3),))


@pytest.fixture(scope="module")
def curve():
    return frequency_response(SYSTEM, FORCE, F, 1.0, 2.5)


def _check(curve, up, down, away=0.03):
    jump_down = next(p.omega for p in curve.turning_points if p.sweep == 1)
    jump_up = next(p.omega for p in curve.turning_points if p.sweep == -1)
    (j_up_sweep,) = up.jumps
    (j_down_sweep,) = down.jumps
    # hysteresis: the up sweep jumps down at the higher fold, the down sweep up at the lower
    assert j_up_sweep.amplitude_after < j_up_sweep.amplitude_before
    assert j_down_sweep.amplitude_after > j_down_sweep.amplitude_before
    assert j_up_sweep.omega == pytest.approx(jump_down, rel=0.01)
    assert j_down_sweep.omega == pytest.approx(jump_up, rel=0.01)
    # steady amplitudes against harmonic balance at H = 7 on the same branch, away from jumps
    hb = HarmonicBalance(SYSTEM, FORCE, F, harmonics=7)
    checked = 0
    for run in (up, down):
        assert run.converged.all()
        for omega, Z in zip(run.omega, run.coefficients):
            if min(abs(omega - jump_down), abs(omega - jump_up)) < away * omega:
                continue
            z, _ = hb.solve(omega, _nearest_on_curve(curve, omega, Z))
            a_hb = np.hypot(*hb.shape(z)[1:3, 0])
            assert np.hypot(*Z[1:3, 0]) == pytest.approx(a_hb, rel=1e-3)
            checked += 1
    assert checked >= 4


def _nearest_on_curve(curve, omega, Z):
    """The continuation's point nearest ``(omega, Z)``: the start of an HB solve there."""
    distance = np.abs(curve.omega - omega) + np.linalg.norm(curve.coefficients - Z, axis=(1, 2))
    return curve.coefficients[np.argmin(distance)].ravel()


def test_hysteresis_small(curve):
    up, down = hysteresis(
        SYSTEM, FORCE, F, [1.4, 1.55, 1.7, 2.0], refine=4, tolerance=1e-4, rtol=1e-7
    )
    _check(curve, up, down)


@pytest.mark.slow
def test_hysteresis_fine(curve):
    omegas = 1.3 * 1.04 ** np.arange(15)  # 1.3 .. 2.25 rad/s in 4% steps
    up, down = hysteresis(SYSTEM, FORCE, F, omegas, refine=5, tolerance=1e-5, rtol=1e-8)
    _check(curve, up, down)


def test_hysteresis_small_on_the_float_rk4(curve):
    """The 1-DOF float engine (RK4, 64 steps a period) meets the same bounds, quickly."""
    up, down = hysteresis(
        SYSTEM, cubic(1.0), F, [1.4, 1.55, 1.7, 2.0], refine=4, tolerance=1e-5, steps_per_period=64
    )
    _check(curve, up, down)


def test_float_rk4_steady_state_converges_at_order_4():
    """A linear oscillator's steady state by the float RK4 against the exact frequency
    response: the error falls 16-fold per halving of the step (slope 4 within 0.3)."""
    S = LinearSystem.single(1.0, 0.4, 1.0)
    omega = 1.3
    X = 1.0 / (1 - omega**2 + 0.4j * omega)
    errors = []
    for N in (16, 32, 64):
        run = stepped_sine(S, cubic(0.0), [1.0], [omega], tolerance=1e-12, steps_per_period=N)
        Z = run.coefficients[0]
        errors.append(abs(Z[1, 0] - 1j * Z[2, 0] - X) / abs(X))
    slopes = -np.diff(np.log2(errors))
    np.testing.assert_allclose(slopes, 4.0, atol=0.3)
    assert errors[-1] < 1e-5


def test_the_transient_end_is_extrapolated():
    """Light damping (zeta = 0.02, decay 0.88 a period): plain iteration would need some
    110 periods to settle to 1e-6; the extrapolated transient settles in a few tens, to the
    exact steady state."""
    S = LinearSystem.single(1.0, 0.04, 1.0)
    omega = 0.9
    run = stepped_sine(S, cubic(0.0), [1.0], [omega], tolerance=1e-6, steps_per_period=256)
    X = 1.0 / (1 - omega**2 + 0.04j * omega)
    Z = run.coefficients[0]
    assert run.converged.all() and run.periods[0] <= 40
    assert Z[1, 0] - 1j * Z[2, 0] == pytest.approx(X, rel=1e-6)


def test_linear_steady_state_is_the_frequency_response():
    S = LinearSystem.single(1.0, 0.4, 1.0)
    run = stepped_sine(S, duffing(0.0), [1.0], [0.7, 1.3], tolerance=1e-7, rtol=1e-9)
    for omega, Z in zip(run.omega, run.coefficients):
        X = 1.0 / (1 - omega**2 + 0.4j * omega)
        assert Z[1, 0] - 1j * Z[2, 0] == pytest.approx(X, rel=1e-5)
    assert run.jumps == () and run.converged.all()


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (
            {"omegas": [1.0, 0.5, 2.0]},
            "`omegas` must be strictly increasing or strictly decreasing",
        ),
        ({"omegas": [0.0, 1.0]}, "`omegas` must be finite and > 0"),
        ({"omegas": [1.0], "max_periods": 1}, r"`max_periods` must be a whole number in 3..100000"),
        ({"omegas": [1.0], "dof": 1}, r"`dof` must be a DOF column in 0..0"),
        ({"omegas": [1.0], "initial_state": [0.0]}, r"`initial_state` must have shape \(2,\)"),
        ({"omegas": [1.0], "rtol": 0.1}, r"`rtol` must be in \[1e-13, 1e-3\]"),
        ({"omegas": np.linspace(1, 2, 1000), "max_periods": 100_000}, "the limit is 10000000"),
        (
            {"omegas": [1.0], "steps_per_period": 8},
            r"`steps_per_period` must be a whole number in 15..4096",
        ),
    ],
)
def test_input_errors(kwargs, match):
    with pytest.raises(ValueError, match=match):
        stepped_sine(SYSTEM, FORCE, F, **kwargs)


def test_the_float_engine_is_of_one_dof():
    S = LinearSystem(np.eye(2), np.eye(2) * 0.1, np.array([[2.0, -1.0], [-1.0, 2.0]]))
    with pytest.raises(ValueError, match="`steps_per_period` is of a 1-DOF system"):
        stepped_sine(S, cubic(0.0, n=2), [1.0, 0.0], [1.0], steps_per_period=64)

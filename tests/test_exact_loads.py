"""The exact reference under every load but a chirp, against closed forms (1e-10 relative)
and, for a 2-DOF system under all of them at once, a piecewise DOP853 solve (1e-9)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from springmass.integrators.exact import exact_trajectory
from springmass.integrators.exact_loads import exact_load_trajectory, reference_kind
from springmass.integrators.fixed_step import augment
from springmass.loads import Chirp, Impulse, LoadSum, Pulse, Ramp, Step, Table, Unbalance
from springmass.system import HarmonicForce, LinearSystem

# 1 DOF: m = 2 kg, omega_n = 3 rad/s, zeta = 0.05
MASS, OMEGA_N, ZETA = 2.0, 3.0, 0.05
STIFFNESS = MASS * OMEGA_N**2
OMEGA_D = OMEGA_N * np.sqrt(1 - ZETA**2)
ONE = LinearSystem.single(MASS, 2 * ZETA * OMEGA_N * MASS, STIFFNESS)
H = 0.01
T = np.arange(801) * H  # 8 s
REST = np.zeros((2, 1))
RTOL = 1e-10


def x_of(load, system=ONE, y0=REST, t=T):
    return exact_load_trajectory(system, load, y0, t)[0, :, 0]


def assert_close(x, expected, rtol=RTOL):
    """Agreement relative to the largest |expected|: the tolerance the issue states."""
    np.testing.assert_allclose(x, expected, rtol=0, atol=rtol * np.max(np.abs(expected)))


def step_response(t, force=1.0):
    """x = (F/k)(1 - e^{-zeta wn t}(cos wd t + zeta / sqrt(1 - zeta^2) sin wd t)), t >= 0."""
    t = np.maximum(t, 0.0)
    decay = np.exp(-ZETA * OMEGA_N * t)
    shape = np.cos(OMEGA_D * t) + ZETA / np.sqrt(1 - ZETA**2) * np.sin(OMEGA_D * t)
    return force / STIFFNESS * (1 - decay * shape)


def ramp_response(t, slope=1.0):
    """m x'' + c x' + k x = slope * t from rest, t >= 0: x_p = (slope/k)(t - c/k) plus the
    free decay that cancels x_p(0) = -slope c/k^2 and x_p'(0) = slope/k."""
    t = np.maximum(t, 0.0)
    c_over_k = 2 * ZETA / OMEGA_N
    c1 = slope / STIFFNESS * c_over_k
    c2 = (ZETA * OMEGA_N * c1 - slope / STIFFNESS) / OMEGA_D
    free = np.exp(-ZETA * OMEGA_N * t) * (c1 * np.cos(OMEGA_D * t) + c2 * np.sin(OMEGA_D * t))
    return slope / STIFFNESS * (t - c_over_k) + free


@pytest.mark.parametrize("start", [0.0, 0.5, 0.505, 1.2345])  # on and between output times
def test_step_response(start):
    assert_close(x_of(Step([3.0], start=start)), step_response(T - start, 3.0))


def test_step_response_at_critical_damping():
    # repeated root: x = (F/k)(1 - e^{-wn t}(1 + wn t))
    system = LinearSystem.single(MASS, 2 * OMEGA_N * MASS, STIFFNESS)
    x = x_of(Step([1.0], start=0.0), system)
    expected = (1 - np.exp(-OMEGA_N * T) * (1 + OMEGA_N * T)) / STIFFNESS
    assert_close(x, expected)


def test_step_on_a_free_mass():
    # no spring, no damper: a double Jordan block; x = F t^2 / (2 m)
    x = x_of(Step([4.0], start=0.25), LinearSystem.single(MASS, 0.0, 0.0))
    assert_close(x, 4.0 * np.maximum(T - 0.25, 0) ** 2 / (2 * MASS))


@pytest.mark.parametrize(("start", "duration"), [(0.5, 1.0), (0.123, 0.0456)])
def test_rectangular_pulse_is_two_steps(start, duration):
    pulse = Pulse([2.0], duration, start=start, shape="rectangular")
    expected = step_response(T - start, 2.0) - step_response(T - start - duration, 2.0)
    assert_close(x_of(pulse), expected)


@pytest.mark.parametrize(("start", "rise"), [(0.0, 1.0), (0.3, 0.777)])
def test_ramp(start, rise):
    slope = 5.0 / rise
    expected = ramp_response(T - start, slope) - ramp_response(T - start - rise, slope)
    assert_close(x_of(Ramp([5.0], start=start, rise_time=rise)), expected)


def test_triangular_pulse_is_three_ramps():
    start, d, peak = 0.217, 0.6, 4.0
    slope = 2 * peak / d
    tau = T - start
    expected = slope * (
        ramp_response(tau) - 2 * ramp_response(tau - d / 2) + ramp_response(tau - d)
    )
    assert_close(x_of(Pulse([peak], d, start=start, shape="triangular")), expected)


def test_half_sine_pulse_undamped():
    # m x'' + k x = A sin(W tau) on 0 <= tau <= d, W = pi/d, r = W/wn:
    # x = (A/k)/(1 - r^2) (sin W tau - r sin wn tau), then free vibration from x(d), v(d)
    system = LinearSystem.single(MASS, 0.0, STIFFNESS)
    start, d, A = 0.333, 0.4, 7.0
    W = np.pi / d
    r = W / OMEGA_N
    gain = A / STIFFNESS / (1 - r**2)

    def inside(tau):
        return gain * (np.sin(W * tau) - r * np.sin(OMEGA_N * tau))

    xd = inside(d)
    vd = gain * (W * np.cos(W * d) - r * OMEGA_N * np.cos(OMEGA_N * d))
    tau = T - start
    after = xd * np.cos(OMEGA_N * (tau - d)) + vd / OMEGA_N * np.sin(OMEGA_N * (tau - d))
    expected = np.where(tau < 0, 0.0, np.where(tau <= d, inside(tau), after))
    assert_close(x_of(Pulse([A], d, start=start, shape="half-sine"), system), expected)


def piecewise_solve(system, load, y0, t, events):
    """DOP853 (rtol 1e-12, atol 1e-14) from event to event, the load taken from inside each
    interval (its left limit at the interval's end) and impulses added as velocity jumps."""
    from scipy.integrate import solve_ivp

    A, B = system.state_matrices()
    jumps = {at: B @ j for at, j in load.impulses()}
    edges = np.unique(np.concatenate(([0.0, t[-1]], [e for e in events if 0 < e < t[-1]])))
    out = np.empty((y0.size, t.size))
    y = y0 + jumps.get(0.0, 0.0)
    for a, b in itertools.pairwise(edges):

        def rhs(s, y, b=b):
            return A @ y + B @ (load(s) if s < b else load.left_limit(s))

        last = b == edges[-1]
        inside = (t >= a) & ((t <= b) if last else (t < b))
        at = np.union1d(t[inside], [b])  # the interval's output times and its end
        sol = solve_ivp(rhs, (a, b), y, "DOP853", t_eval=at, rtol=1e-12, atol=1e-14)
        out[:, inside] = sol.y[:, : np.count_nonzero(inside)]
        y = sol.y[:, -1] + jumps.get(b, 0.0)
    return out


def test_half_sine_pulse_damped_against_adaptive_solve():
    pulse = Pulse([7.0], 0.4, start=0.333, shape="half-sine")
    y0 = np.array([0.01, -0.02])
    expected = piecewise_solve(ONE, pulse, y0, T, pulse.breakpoints())
    got = exact_load_trajectory(ONE, pulse, y0[:, None], T)[:, :, 0]
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9 * np.max(np.abs(expected)))


@pytest.mark.parametrize("at", [0.0, 0.333, 2.0])
def test_impulse_response(at):
    # x = J e^{-zeta wn t} sin(wd t) / (m wd); the state at the impulse is the one after it
    J = 0.8
    tau = np.maximum(T - at, 0.0)
    expected = J * np.exp(-ZETA * OMEGA_N * tau) * np.sin(OMEGA_D * tau) / (MASS * OMEGA_D)
    y = exact_load_trajectory(ONE, Impulse([J], at=at), REST, T)[:, :, 0]
    assert_close(y[0], expected)
    if at in T:
        assert y[1, np.flatnonzero(T == at)[0]] == pytest.approx(J / MASS, rel=1e-14)


def test_impulses_outside_the_run_are_ignored():
    load = LoadSum([Impulse([1.0], at=-0.5), Impulse([1.0], at=T[-1] + 0.1)])
    np.testing.assert_array_equal(x_of(load), np.zeros(T.size))


@pytest.mark.parametrize("end", [1.0, 1.0051])  # the ramp's corner on / off the output grid
def test_table_equal_to_a_ramp_matches_the_ramp(end):
    ramp = Ramp([5.0], start=0.0, rise_time=end)
    table = Table([0.0, end, T[-1] + 1.0], [[0.0], [5.0], [5.0]])
    expected = x_of(ramp)
    assert_close(x_of(table), expected, rtol=1e-12)
    assert_close(expected, ramp_response(T, 5 / end) - ramp_response(T - end, 5 / end))


def test_table_sampled_on_the_output_grid_matches_the_ramp():
    ramp = Ramp([5.0], start=0.0, rise_time=1.0)
    assert_close(x_of(Table(T, ramp(T))), x_of(ramp), rtol=1e-12)


def test_table_on_a_finer_grid_than_the_output():
    # ten samples per output step: nine breakpoints inside every step
    fine = np.arange(8001) * 1e-3
    ramp = Ramp([5.0], start=0.0, rise_time=1.0)
    assert_close(x_of(Table(fine, ramp(fine))), x_of(ramp), rtol=1e-12)


def two_dof():
    M = np.diag([1.0, 2.0])
    K = np.array([[30.0, -10.0], [-10.0, 10.0]])
    return LinearSystem(M, 0.02 * M + 0.003 * K, K)


def every_exact_load():
    rng = np.random.default_rng(11)
    times = np.sort(rng.uniform(0.0, 3.0, 40))
    return LoadSum(
        [
            Step([1.0, -0.5], start=0.2555),
            Ramp([0.0, 2.0], start=0.5, rise_time=0.7321),
            Pulse([3.0, 1.0], 0.1234, start=1.0001, shape="rectangular"),
            Pulse([0.0, 4.0], 0.3, start=1.5, shape="half-sine"),
            Pulse([2.0, 2.0], 0.4, start=2.2222, shape="triangular"),
            Impulse([0.3, -0.1], at=0.7777),
            Impulse([0.0, 0.2], at=3.0),
            Table(times, rng.normal(size=(40, 2))),
            HarmonicForce([0.5, 0.25], 4.0, 0.3),
            Unbalance(0.01, 7.0, 0.1, direction=[1.0, 0.0]),
        ]
    )


def test_two_dof_under_every_exact_load_against_a_piecewise_adaptive_solve():
    system, load = two_dof(), every_exact_load()
    t = np.arange(501) * H  # 5 s
    y0 = np.array([0.05, -0.02, 0.1, 0.0])
    expected = piecewise_solve(system, load, y0, t, load.breakpoints())
    got = exact_load_trajectory(system, load, y0[:, None], t)[:, :, 0]
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9 * np.max(np.abs(expected)))


def test_initial_states_are_columns_and_superpose():
    system, load = two_dof(), every_exact_load()
    t = np.arange(301) * H
    y0 = np.random.default_rng(3).normal(size=(4, 3))
    together = exact_load_trajectory(system, load, y0, t)
    for i in range(3):
        alone = exact_load_trajectory(system, load, y0[:, i : i + 1], t)
        np.testing.assert_allclose(together[:, :, i], alone[:, :, 0], rtol=1e-14, atol=1e-15)
    free = exact_load_trajectory(system, None, y0, t)
    forced = exact_load_trajectory(system, load, np.zeros((4, 1)), t)
    np.testing.assert_allclose(together, free + forced, rtol=0, atol=1e-13)


@pytest.mark.parametrize(
    "force",
    [
        HarmonicForce([1.0, -0.5], 2.5, 0.7),
        HarmonicForce([1.0, 0.0], np.sqrt((70 - np.sqrt(3300)) / 4), 0.0),  # two_dof's 1st mode
        Unbalance(0.02, 3.0, direction=[0.0, 1.0]),
    ],
)
def test_harmonic_loads_match_exact_trajectory(force, paper_two_dof):
    harmonic = force.as_harmonic() if isinstance(force, Unbalance) else force
    y0 = np.array([[0.1, 0.0], [0.0, 0.2], [0.0, 0.0], [0.3, 0.0]])
    n_steps = 2000
    t = np.arange(n_steps + 1) * H
    undamped = LinearSystem(two_dof().M, np.zeros((2, 2)), two_dof().K)  # t sin t at resonance
    for system in (paper_two_dof, two_dof(), undamped):
        expected = exact_trajectory(system, harmonic, augment(y0, harmonic), H, n_steps)[:4]
        got = exact_load_trajectory(system, force, y0, t)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12 * np.max(np.abs(expected)))


def test_free_vibration_and_a_single_output_time():
    y0 = np.array([[1.0], [0.0]])
    free = exact_load_trajectory(ONE, None, y0, T)
    expected = exact_trajectory(ONE, None, y0, H, T.size - 1)
    np.testing.assert_allclose(free, expected, rtol=0, atol=1e-15)
    only = exact_load_trajectory(ONE, Impulse([2.0]), y0, [0.0])
    np.testing.assert_array_equal(only[:, :, 0], [[1.0], [1.0]])


def test_reference_kind():
    chirp = Chirp([1.0], 1.0, 5.0, 10.0)
    assert reference_kind(chirp) == "adaptive"
    assert reference_kind(LoadSum([Step([1.0]), chirp])) == "adaptive"
    for load in (None, HarmonicForce([1.0], 1.0), Step([1.0]), every_exact_load()):
        assert reference_kind(load) == "exact"
    with pytest.raises(ValueError, match="chirp"):
        exact_load_trajectory(ONE, chirp, REST, T)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"t": [0.0, 0.1, 0.3]}, r"`t` must be uniform"),
        ({"t": [0.1, 0.2]}, r"`t` must be a vector of output times starting at 0"),
        ({"y0": np.zeros((3, 1))}, r"`y0` must be a finite array of shape \(2, m\)"),
        ({"y0": np.full((2, 1), np.nan)}, r"`y0` must be a finite array"),
        ({"load": Step([1.0, 2.0])}, r"`load` has 2 DOF but the system has 1"),
        ({"load": 3.0}, r"`load` must be a Load or a HarmonicForce"),
        ({"system": "spring"}, r"`system` must be a LinearSystem"),
    ],
)
def test_invalid_arguments_are_named(kwargs, match):
    args = {"system": ONE, "load": Step([1.0]), "y0": REST, "t": T[:5]} | kwargs
    with pytest.raises(ValueError, match=match):
        exact_load_trajectory(**args)

"""Load types: values at hand-checked times, limits at jumps, breakpoints, pieces, checks."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.loads import Chirp, Impulse, LoadSum, Pulse, Ramp, Step, Table, Unbalance
from springmass.system import HarmonicForce

A2 = np.array([2.0, -1.0])


def test_step_values_and_right_limit():
    load = Step(A2, start=0.5)
    t = np.array([0.0, 0.4999, 0.5, 3.0])
    np.testing.assert_array_equal(load(t), [[0, 0], [0, 0], [2, -1], [2, -1]])
    np.testing.assert_array_equal(load.left_limit(0.5), [0, 0])
    assert load(0.5).shape == (2,)
    np.testing.assert_array_equal(load.breakpoints(), [0.5])
    assert load.impulses() == ()


def test_ramp_rises_linearly_then_holds():
    load = Ramp([4.0], start=1.0, rise_time=2.0)
    t = np.array([0.0, 1.0, 1.5, 2.0, 3.0, 10.0])
    np.testing.assert_allclose(load(t)[:, 0], [0, 0, 1, 2, 4, 4], rtol=0, atol=1e-15)
    np.testing.assert_array_equal(load.breakpoints(), [1.0, 3.0])


@pytest.mark.parametrize(
    ("shape", "values", "breakpoints"),
    [
        # times 0, 1, 1.25, 1.5, 2, 2.5 for a pulse on [1, 2]
        ("rectangular", [0, 3, 3, 3, 0, 0], [1, 2]),
        ("half-sine", [0, 0, 3 * np.sqrt(0.5), 3, 0, 0], [1, 2]),
        ("triangular", [0, 0, 1.5, 3, 0, 0], [1, 1.5, 2]),
    ],
)
def test_pulse_shapes(shape, values, breakpoints):
    load = Pulse([3.0], duration=1.0, start=1.0, shape=shape)
    t = np.array([0.0, 1.0, 1.25, 1.5, 2.0, 2.5])
    np.testing.assert_allclose(load(t)[:, 0], values, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(load.breakpoints(), breakpoints)


def test_rectangular_pulse_limits_at_both_edges():
    load = Pulse([3.0], duration=1.0, start=1.0, shape="rectangular")
    assert load(1.0)[0] == 3 and load.left_limit(1.0)[0] == 0
    assert load(2.0)[0] == 0 and load.left_limit(2.0)[0] == 3


def test_impulse_is_zero_force_with_one_impulse():
    load = Impulse([0.5, 0.0], at=0.2)
    np.testing.assert_array_equal(load(np.array([0.0, 0.2, 1.0])), np.zeros((3, 2)))
    ((at, magnitude),) = load.impulses()
    assert at == 0.2
    np.testing.assert_array_equal(magnitude, [0.5, 0.0])
    np.testing.assert_array_equal(load.breakpoints(), [0.2])


def test_table_interpolates_and_is_zero_outside():
    load = Table([1.0, 2.0, 4.0], [[1.0, 0.0], [3.0, 2.0], [5.0, -2.0]])
    t = np.array([0.0, 1.0, 1.5, 2.0, 3.0, 3.999, 4.0, 5.0])
    expected = [[0, 0], [1, 0], [2, 1], [3, 2], [4, 0], [4.999, -1.998], [0, 0], [0, 0]]
    np.testing.assert_allclose(load(t), expected, rtol=1e-12, atol=1e-15)
    # the jumps at the ends of the record: 0 -> values[0] at time[0], values[-1] -> 0 after
    np.testing.assert_array_equal(load.left_limit(1.0), [0, 0])
    np.testing.assert_array_equal(load.left_limit(4.0), [5, -2])
    np.testing.assert_array_equal(load.left_limit(2.0), [3, 2])  # continuous inside
    np.testing.assert_array_equal(load.breakpoints(), [1, 2, 4])
    assert load(3.0).shape == (2,)


def test_table_of_one_dof_accepts_a_vector_of_values():
    load = Table([0.0, 1.0], [0.0, 2.0])
    assert load.n_dof == 1
    np.testing.assert_allclose(load(0.25), [0.5])


def test_chirp_linear_and_log_frequency_and_angle():
    linear = Chirp([1.0], start_frequency=1.0, stop_frequency=3.0, sweep_duration=2.0)
    # theta(t) = w0 t + (w1 - w0) t^2 / (2 T) in the sweep, then w1 more per second
    np.testing.assert_allclose(linear.angle([1.0, 2.0, 3.0]), [1.5, 4.0, 7.0], rtol=1e-15)
    np.testing.assert_allclose(linear.frequency([0.0, 1.0, 5.0]), [1.0, 2.0, 3.0])
    np.testing.assert_allclose(linear(1.0), [np.cos(1.5)], rtol=1e-15)
    log = Chirp([1.0], 1.0, 4.0, 2.0, spacing="log", phase=0.5)
    # theta = phase + w0 T (r^(t/T) - 1) / ln r with r = 4: at t = 1, 2 / ln 4
    np.testing.assert_allclose(log.angle(1.0), 0.5 + 2 / np.log(4.0), rtol=1e-15)
    np.testing.assert_allclose(log.frequency(1.0), 2.0, rtol=1e-15)
    # the frequency is the angle's derivative
    t, dt = np.linspace(0.1, 2.9, 15), 1e-6
    for load in (linear, log):
        slope = (load.angle(t + dt) - load.angle(t - dt)) / (2 * dt)
        np.testing.assert_allclose(slope, load.frequency(t), rtol=1e-8)
    np.testing.assert_array_equal(log.breakpoints(), [2.0])
    with pytest.raises(ValueError, match="adaptive"):
        log.pieces(0.0, 1.0)


def test_unbalance_equals_its_harmonic_force():
    load = Unbalance(0.01, 50.0, phase=0.3, direction=[1.0, 0.5])
    force = HarmonicForce(0.01 * 2500 * np.array([1.0, 0.5]), 50.0, 0.3)
    t = np.linspace(0, 1, 101)
    np.testing.assert_array_equal(load(t), load.as_harmonic()(t))
    np.testing.assert_allclose(load(t), force(t), rtol=1e-15, atol=1e-15)
    np.testing.assert_allclose(load.as_harmonic().amplitude, [25.0, 12.5], rtol=1e-15)
    assert load.breakpoints().size == 0 and load.impulses() == ()


def test_load_sum_adds_values_and_merges_breakpoints_and_impulses():
    loads = [
        Step([1.0], start=0.5),
        Pulse([2.0], 0.2, start=0.4, shape="triangular"),
        HarmonicForce([1.0], 2.0),
        Impulse([3.0], at=0.7),
        Impulse([1.0], at=0.1),
    ]
    total = LoadSum(loads)
    t = np.array([0.0, 0.5, 1.0])
    np.testing.assert_allclose(total(t), sum(load(t) for load in loads), rtol=1e-15)
    np.testing.assert_allclose(total.breakpoints(), [0.1, 0.4, 0.5, 0.6, 0.7], rtol=1e-15)
    assert [at for at, _ in total.impulses()] == [0.1, 0.7]
    assert total.n_dof == 1


def test_pieces_describe_the_load_exactly():
    # each piece: linear part from start to end, plus the active harmonic terms
    total = LoadSum(
        [
            Ramp([2.0], start=0.0, rise_time=1.0),
            Pulse([1.0], 0.5, start=1.0, shape="half-sine"),
            Table([0.0, 0.3, 2.0], [1.0, -1.0, 0.5]),
            HarmonicForce([0.7], 3.0, 0.2),
            Unbalance(0.1, 2.0, direction=[1.0]),
        ]
    )
    edges = np.unique(np.concatenate([total.breakpoints(), [2.5]]))
    t0, t1 = edges[:-1], edges[1:]
    pieces = total.pieces(t0, t1)
    s = np.linspace(0.0, 1.0, 7)
    for i in range(t0.size):
        t = t0[i] + s * (t1[i] - t0[i])
        f = pieces.start[i] + np.multiply.outer(s, pieces.end[i] - pieces.start[i])
        for term in pieces.harmonics:
            w = term.omega * (t - term.origin)
            f = f + term.active[i] * (np.column_stack((np.cos(w), np.sin(w))) @ term.quadrature.T)
        inner = total(t[1:-1])
        np.testing.assert_allclose(f[1:-1], inner, rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose(f[0], total(t0[i]), atol=1e-13)
        np.testing.assert_allclose(f[-1], total.left_limit(t1[i]), atol=1e-13)


@pytest.mark.parametrize(
    ("make", "match"),
    [
        (lambda: Step([1.0], start=np.nan), r"`start` must be a finite number; got nan"),
        (lambda: Step([[1.0, 2.0]]), r"`amplitude` must be a vector of shape \(n,\)"),
        (lambda: Step([1.0, np.inf]), r"`amplitude` must be finite; amplitude\[1\] is inf"),
        (lambda: Step("x"), r"`amplitude` must hold real numbers"),
        (lambda: Ramp([1.0], rise_time=0.0), r"`rise_time` must be a finite number > 0; got 0"),
        (
            lambda: Pulse([1.0], duration=-1, shape="rectangular"),
            r"`duration` must be a finite number > 0; got -1",
        ),
        (
            lambda: Pulse([1.0], duration=1, shape="square"),
            r"`shape` must be one of rectangular, half-sine, triangular; got 'square'",
        ),
        (lambda: Impulse([1.0], at=[0, 1]), r"`at` must be one number; got shape \(2,\)"),
        (
            lambda: Chirp([1.0], 0.0, 1.0, 1.0),
            r"`start_frequency` must be a finite number > 0; got 0",
        ),
        (lambda: Chirp([1.0], 1.0, -2.0, 1.0), r"`stop_frequency` must be a finite number > 0"),
        (lambda: Chirp([1.0], 1.0, 2.0, 0.0), r"`sweep_duration` must be a finite number > 0"),
        (lambda: Chirp([1.0], 1.0, 2.0, 1.0, spacing="cubic"), r"`spacing` must be one of"),
        (lambda: Table([0.0], [1.0]), r"`time` must be a vector of 2 to 1,000,000 samples"),
        (
            lambda: Table([0.0, 2.0, 1.0], [1.0, 2.0, 3.0]),
            r"`time` must be strictly increasing; time\[2\] = 1 follows time\[1\] = 2",
        ),
        (lambda: Table([0.0, np.nan], [1.0, 2.0]), r"`time` must be finite; time\[1\] is nan"),
        (
            lambda: Table([0.0, 1.0], [[1.0, 2.0], [3.0, np.nan]]),
            r"`values` must be finite; values\[1, 1\] is nan",
        ),
        (
            lambda: Table([0.0, 1.0, 2.0], [1.0, 2.0]),
            r"`values` must have shape \(3, n\), one row per time; got shape \(2,\)",
        ),
        (
            lambda: Unbalance(-0.1, 1.0, direction=[1.0]),
            r"`mass_eccentricity` must be a finite number >= 0; got -0.1",
        ),
        (
            lambda: Unbalance(0.1, -1.0, direction=[1.0]),
            r"`omega` must be a finite number >= 0; got -1",
        ),
        (lambda: LoadSum([]), r"`loads` must hold at least one load"),
        (lambda: LoadSum(Step([1.0])), r"`loads` must be a sequence of loads"),
        (lambda: LoadSum([Step([1.0]), 3.0]), r"`loads\[1\]` must be a Load or a HarmonicForce"),
        (
            lambda: LoadSum([Step([1.0]), HarmonicForce([1.0, 2.0], 1.0)]),
            r"`loads` must all have the same number of DOF; got 1, 2",
        ),
    ],
)
def test_invalid_parameters_are_named(make, match):
    with pytest.raises(ValueError, match=match):
        make()


def test_table_size_limit(monkeypatch):
    import springmass.loads.table as table

    monkeypatch.setattr(table, "MAX_SAMPLES", 3)
    with pytest.raises(ValueError, match="`time` must be a vector of 2 to 3 samples"):
        Table([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 2.0, 3.0])


def test_loads_are_frozen_and_their_arrays_read_only():
    load = Table([0.0, 1.0], [0.0, 2.0])
    with pytest.raises(AttributeError):
        load.time = np.zeros(2)
    with pytest.raises(ValueError):
        load.values[0, 0] = 1.0


@pytest.mark.parametrize(
    "time",
    [
        np.linspace(-3.0, 7.0, 777),  # uniform: located by division
        0.1 * np.arange(50) + 0.003,
        np.sort(np.random.default_rng(5).uniform(0.0, 10.0, 300)),  # not uniform: searched
    ],
)
def test_table_matches_np_interp_at_and_beside_every_sample(time):
    values = np.random.default_rng(6).normal(size=time.size)
    load = Table(time, values)
    t = np.concatenate(
        (time, np.nextafter(time, np.inf), np.nextafter(time, -np.inf), [time[0] - 1, 1e9])
    )
    inside = np.interp(t, time, values)
    right = np.where((t >= time[0]) & (t < time[-1]), inside, 0.0)
    left = np.where((t > time[0]) & (t <= time[-1]), inside, 0.0)
    np.testing.assert_allclose(load(t)[:, 0], right, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(load.left_limit(t)[:, 0], left, rtol=1e-12, atol=1e-12)

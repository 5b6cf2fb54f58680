"""Every integrator under every load (issue 11): fixed-step order, the map engine against the
loop, adaptive solves against closed forms, ideal impulses, the reference's dispatch."""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest

from springmass.integrators import INTEGRATORS, get_method
from springmass.integrators.adaptive import adaptive_reference
from springmass.integrators.methods import InitialValueProblem, StateOverflow
from springmass.loads import Chirp, Impulse, LoadSum, Pulse, Ramp, Step, Table, Unbalance
from springmass.simulation import integrate
from springmass.system import HarmonicForce, LinearSystem

FIXED = [m.name for m in INTEGRATORS.values() if m.stepping == "fixed"]
ADAPTIVE = [m.name for m in INTEGRATORS.values() if m.stepping == "adaptive"]
SETTINGS = {"rtol": 1e-10, "atol": 1e-12, "max_evaluations": 1_000_000}
HAS_EXACT_LOADS = importlib.util.find_spec("springmass.integrators.exact_loads") is not None
NEEDS_EXACT_LOADS = pytest.mark.skipif(
    not HAS_EXACT_LOADS, reason="springmass.integrators.exact_loads is not written yet"
)


ONE = LinearSystem.single(2.0, 0.4, 8.0)  # omega_n = 2 rad/s, zeta = 0.05
M1, C1, K1 = 2.0, 0.4, 8.0


def problem(system, load, y0, duration, h):
    t = np.arange(round(duration / h) + 1) * h
    return InitialValueProblem(system, load, np.asarray(y0, dtype=float), t, h)


def run(name, p, engine="map"):
    return get_method(name).integrate(p, engine=engine, **SETTINGS)


def two_dof_loads():
    rng = np.random.default_rng(11)
    record_t = np.sort(rng.uniform(0.0, 9.0, 40))
    return {
        "step mid-step": Step([1.5, -0.5], 1.01),  # h = 0.02: between two grid times
        "ramp": Ramp([1.0, 2.0], start=0.5, rise_time=1.003),
        "half-sine pulse": Pulse([3.0, 0.0], 0.317, start=1.0, shape="half-sine"),
        "triangular pulse": Pulse([0.0, 2.0], 0.5, start=2.0, shape="triangular"),
        "table": Table(record_t, rng.normal(size=(40, 2))),
        "impulse on grid": Impulse([0.3, 0.1], 2.0),
        "impulse off grid": Impulse([0.3, 0.1], 2.011),
        "chirp": Chirp([1.0, 0.5], 0.2, 3.0, 8.0),
        "log chirp": Chirp([1.0, 0.5], 0.2, 3.0, 8.0, spacing="log"),
        "unbalance": Unbalance(0.01, 3.0, direction=[1.0, 0.0]),
        "harmonic as a load": LoadSum((HarmonicForce([2.0, 1.0], 0.5, 0.2),)),
        "sum": LoadSum(
            (HarmonicForce([1.0, 0.0], 0.7), Step([0.0, 1.0], 3.005), Impulse([0.2, 0.0], 4.0))
        ),
    }


@pytest.mark.parametrize("load_name", list(two_dof_loads()))
@pytest.mark.parametrize("name", FIXED)
def test_map_engine_equals_the_loop(name, load_name, paper_two_dof):
    y0 = [[0.1, 0.0], [0.0, -0.3], [0.0, 0.2], [0.1, 0.0]]  # two initial states
    p = problem(paper_two_dof, two_dof_loads()[load_name], y0, 10.0, 0.02)
    fast, loop = run(name, p, "map"), run(name, p, "loop")
    scale = np.max(np.abs(loop.states), axis=(1, 2), keepdims=True)
    np.testing.assert_allclose(fast.states / scale, loop.states / scale, rtol=0, atol=1e-12)
    assert fast.warnings == loop.warnings
    assert fast.evaluations == loop.evaluations


@pytest.mark.parametrize("name", FIXED)
def test_a_harmonic_as_a_general_load_gives_the_harmonic_numbers(name, paper_two_dof):
    force = HarmonicForce([2.0, 1.0], 0.5, 0.2)
    y0 = [[0.1], [0.0], [0.0], [0.2]]
    general = run(name, problem(paper_two_dof, LoadSum((force,)), y0, 20.0, 0.05))
    harmonic = run(name, problem(paper_two_dof, force, y0, 20.0, 0.05))
    scale = np.max(np.abs(harmonic.states))
    np.testing.assert_allclose(general.states, harmonic.states, rtol=0, atol=1e-12 * scale)


SMOOTH = Chirp([1.0], 0.3, 2.5, 50.0)  # no breakpoint inside the run: a smooth load
DAMPED = LinearSystem.single(1.0, 0.2, 1.01)  # as in test_integrators' order test


@pytest.mark.parametrize("name", FIXED)
def test_fixed_step_methods_keep_their_order_on_a_smooth_load(name):
    h0 = 0.4 if name == "rk4" else 0.1  # rk4 coarser: its finest error stays above rounding
    steps = h0 / 2.0 ** np.arange(5)
    fine = problem(DAMPED, SMOOTH, [[1.0], [0.5]], 10.0, steps[-1])
    reference = adaptive_reference(DAMPED, SMOOTH, fine.y0, fine.t)[0, :, 0]  # rtol 1e-12
    errors = []
    for every, h in zip(2 ** np.arange(4, -1, -1), steps):
        states = run(name, problem(DAMPED, SMOOTH, [[1.0], [0.5]], 10.0, h)).states
        errors.append(np.max(np.abs(states[0, :, 0] - reference[::every])))
    order = np.polyfit(np.log(steps), np.log(errors), 1)[0]
    assert abs(order - get_method(name).order) < 0.2, f"{name}: fitted order {order:.3f}"


def step_response(t, x0, v0, F, start):
    """1-DOF ``M x'' + C x' + K x = F H(t - start)``, underdamped, from ``(x0, v0)`` [m].

    Free part ``e^{-zeta wn t} (x0 cos wd t + (v0 + zeta wn x0) / wd sin wd t)``, plus for
    ``tau = t - start >= 0`` the step response ``F / K (1 - e^{-zeta wn tau} (cos wd tau +
    zeta wn / wd sin wd tau))`` (zero state and slope at ``tau = 0``)."""
    wn = np.sqrt(K1 / M1)
    zeta = C1 / (2 * np.sqrt(K1 * M1))
    wd, decay = wn * np.sqrt(1 - zeta**2), zeta * wn
    free = np.exp(-decay * t) * (x0 * np.cos(wd * t) + (v0 + decay * x0) / wd * np.sin(wd * t))
    tau = np.maximum(t - start, 0.0)
    forced = (
        F / K1 * (1 - np.exp(-decay * tau) * (np.cos(wd * tau) + decay / wd * np.sin(wd * tau)))
    )
    return free + np.where(t >= start, forced, 0.0)


def impulse_response(t, J, at):
    """1-DOF at rest struck by ``J`` [N s] at ``at``: ``J e^{-zeta wn tau} sin(wd tau) / (M wd)``
    [m]."""
    wn = np.sqrt(K1 / M1)
    zeta = C1 / (2 * np.sqrt(K1 * M1))
    wd, tau = wn * np.sqrt(1 - zeta**2), np.maximum(t - at, 0.0)
    return np.where(t >= at, J * np.exp(-zeta * wn * tau) * np.sin(wd * tau) / (M1 * wd), 0.0)


@pytest.mark.parametrize("name", ADAPTIVE)
def test_adaptive_methods_meet_the_closed_form_step_response(name):
    p = problem(ONE, Step([3.0], 2.345), [[0.1], [-0.2]], 10.0, 0.01)  # start between outputs
    result = run(name, p)
    assert result.failures == ()
    expected = step_response(p.t, 0.1, -0.2, 3.0, 2.345)
    np.testing.assert_allclose(result.states[0, :, 0], expected, rtol=0, atol=1e-8)


@pytest.mark.parametrize("at", [0.0, 3.0, 3.0037])
@pytest.mark.parametrize("name", ADAPTIVE)
def test_adaptive_methods_apply_an_impulse_as_a_jump_at_its_time(name, at):
    p = problem(ONE, Impulse([1.5], at), [[0.0], [0.0]], 10.0, 0.01)
    result = run(name, p)
    np.testing.assert_allclose(result.states[0, :, 0], impulse_response(p.t, 1.5, at), atol=1e-8)
    if at == 0.0:  # the state reported at the impulse's time is the one just after it
        assert result.states[1, 0, 0] == pytest.approx(1.5 / M1, rel=1e-12)


@pytest.mark.parametrize("name", FIXED)
def test_a_fixed_step_method_applies_an_impulse_at_its_grid_time(name):
    p = problem(ONE, Impulse([1.5], 3.0), [[0.0], [0.0]], 6.0, 0.01)
    result = run(name, p)
    assert result.warnings == ()
    assert np.all(result.states[:, :300] == 0.0)
    assert result.states[1, 300, 0] == pytest.approx(1.5 / M1, rel=1e-15)  # M^-1 J, at t_300
    assert result.states[0, 300, 0] == 0.0


@pytest.mark.parametrize("engine", ["map", "loop"])
def test_an_impulse_off_the_grid_is_applied_at_the_next_step_with_a_warning(engine):
    late = run("rk4", problem(ONE, Impulse([1.5], 3.0037), [[0.0], [0.0]], 6.0, 0.01), engine)
    on_grid = run("rk4", problem(ONE, Impulse([1.5], 3.01), [[0.0], [0.0]], 6.0, 0.01), engine)
    np.testing.assert_array_equal(late.states, on_grid.states)
    (warning,) = late.warnings
    assert "impulse at t = 3.0037 s is not on the step grid" in warning
    assert "next step, t = 3.01 s" in warning


def test_an_impulse_at_the_start_is_in_the_first_state():
    p = problem(ONE, Impulse([1.5], 0.0), [[0.1], [0.0]], 1.0, 0.01)
    for name in FIXED:
        for engine in ("map", "loop"):
            states = run(name, p, engine).states
            np.testing.assert_array_equal(states[:, 0, 0], [0.1, 0.75])


def test_fixed_step_impulse_response_converges_at_the_method_order():
    errors = []
    for h in (0.04, 0.02, 0.01):
        p = problem(ONE, Impulse([1.5], 1.0), [[0.0], [0.0]], 8.0, h)
        errors.append(
            np.max(np.abs(run("rk4", p).states[0, :, 0] - impulse_response(p.t, 1.5, 1.0)))
        )
    assert np.log2(errors[0] / errors[1]) == pytest.approx(4, abs=0.2)
    assert np.log2(errors[1] / errors[2]) == pytest.approx(4, abs=0.2)


def test_both_engines_report_the_same_overflow_under_a_load():
    stiff = LinearSystem.single(1.0, 0.0, 1e4)  # euler at omega h = 10 grows 100x a step
    p = problem(stiff, Step([1.0], 0.05), [[1.0], [0.0]], 40.0, 0.1)
    reached = []
    for engine in ("map", "loop"):
        with pytest.raises(StateOverflow) as caught:
            run("euler", p, engine)
        reached.append(caught.value.reached)
    assert reached[0] == reached[1] < p.t.size


def test_an_impulse_at_the_last_time_is_in_the_last_state():
    p = problem(ONE, Impulse([1.5], 2.0), [[0.0], [0.0]], 2.0, 0.01)
    for name in ("rk4", "dop853"):
        states = run(name, p).states
        assert states[1, -1, 0] == pytest.approx(0.75, rel=1e-12)
        assert np.all(states[:, :-1] == 0.0)


def test_an_adaptive_solver_over_budget_under_a_load_stops_with_nan_after_it():
    record = Table(np.linspace(0.0, 10.0, 500), np.sin(np.linspace(0.0, 10.0, 500))[:, None])
    p = problem(ONE, record, [[0.0], [0.0]], 10.0, 0.01)
    result = get_method("rk45").integrate(
        p, rtol=1e-10, atol=1e-12, max_evaluations=2_000, engine="map"
    )
    (failure,) = result.failures
    assert "rk45 stopped at t = " in failure and "simulation.max_evaluations = 2,000" in failure
    done = np.isfinite(result.states[0, :, 0])
    assert 1 < done.sum() < p.t.size and np.all(done[: done.sum()])
    assert result.evaluations > 2_000


def test_the_adaptive_reference_of_a_chirp_is_tight():
    load = Chirp([1.0], 0.2, 3.0, 6.0)  # the sweep ends inside the run: a breakpoint
    p = problem(ONE, load, [[0.2], [0.0]], 10.0, 0.01)
    assert p.reference_kind == "adaptive"
    fine = run("rk4", problem(ONE, load, [[0.2], [0.0]], 10.0, 0.001)).states[:, ::10]
    np.testing.assert_allclose(p.reference, fine, rtol=0, atol=1e-11)


@pytest.mark.parametrize(
    ("force", "kind"),
    [
        (None, "exact"),
        (HarmonicForce([1.0], 0.8), "exact"),
        (Step([1.0], 0.5), "exact"),
        (Table([0.0, 1.0], [1.0, 0.0]), "exact"),
        (LoadSum((HarmonicForce([1.0], 0.8), Impulse([1.0], 0.2))), "exact"),
        (Chirp([1.0], 0.2, 3.0, 6.0), "adaptive"),
        (LoadSum((Step([1.0], 0.5), Chirp([1.0], 0.2, 3.0, 6.0))), "adaptive"),
    ],
)
def test_the_reference_kind_says_whether_the_reference_is_exact(force, kind):
    assert problem(ONE, force, [[1.0], [0.0]], 1.0, 0.1).reference_kind == kind


@NEEDS_EXACT_LOADS
@pytest.mark.parametrize("name", [*FIXED, *ADAPTIVE, "exact"])
def test_integrate_takes_a_load_and_measures_against_the_exact_reference(name):
    ts = integrate(ONE, Step([3.0], 2.345), [[0.1]], [[-0.2]], 10.0, 0.01, name)
    expected = step_response(ts.t, 0.1, -0.2, 3.0, 2.345)
    np.testing.assert_allclose(ts.x_exact[0, :, 0], expected, rtol=0, atol=1e-10)
    # a jump between grid times costs a fixed-step method an O(h) error (rk4: 2e-3 m of
    # 0.64 m here); euler's own first-order error is 2e-2 m
    assert ts.max_error < 5e-2 * np.max(np.abs(expected))


@NEEDS_EXACT_LOADS
def test_integrate_warns_of_an_impulse_off_the_step_grid():
    ts = integrate(ONE, Impulse([1.5], 3.0037), [[0.0]], [[0.0]], 6.0, 0.01, "newmark")
    assert any("impulse at t = 3.0037 s is not on the step grid" in w for w in ts.warnings)
    exact = integrate(ONE, Impulse([1.5], 3.0037), [[0.0]], [[0.0]], 6.0, 0.01, "exact")
    assert not any("impulse" in w for w in exact.warnings)


def test_integrate_takes_a_chirp_against_its_adaptive_reference():
    ts = integrate(ONE, Chirp([1.0], 0.2, 3.0, 6.0), [[0.2]], [[0.0]], 10.0, 0.01, "rk4")
    assert 0 < ts.max_error < 1e-8  # rk4 at 100 steps per period of the fastest motion
    assert ts.warnings == ()


def test_integrate_refuses_a_load_on_the_wrong_number_of_dof():
    with pytest.raises(ValueError, match=r"`force` must act on 1 DOF; got a load of 2"):
        integrate(ONE, Step([1.0, 2.0]), [[0.0]], [[0.0]], 1.0, 0.1)


@pytest.mark.parametrize("name", ["euler", "euler-cromer", "rk2", "rk4", "verlet", "newmark"])
@pytest.mark.parametrize("engine", ["map", "loop"])
def test_a_jump_on_a_grid_time_belongs_to_the_step_it_starts(name, engine):
    """Regression: a step load starting on an output time (0.5 s, step 0.01 s) cost rk4 an
    O(h) error, 1.4e-3 m against 3.1e-7 m for the same step at t = 0: the step ending at
    0.5 s evaluated the load after the jump at its last stage. Shifted in time, the run
    must be the t = 0 run, shifted, to rounding."""
    from springmass.loads import Step
    from springmass.simulation import integrate
    from springmass.system import LinearSystem

    system = LinearSystem.single(1.0, 2.0, 100.0)
    at_zero = integrate(system, Step(amplitude=[10.0], start=0.0), [0.0], [0.0], 1.5, 0.01, name)
    later = integrate(
        system, Step(amplitude=[10.0], start=0.5), [0.0], [0.0], 2.0, 0.01, name, engine=engine
    )
    np.testing.assert_allclose(later.x[0, 50:, 0], at_zero.x[0, :, 0], rtol=0, atol=1e-12)
    assert np.all(later.x[0, :51, 0] == 0.0)  # at rest until the load starts

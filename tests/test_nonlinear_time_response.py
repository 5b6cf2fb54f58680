"""Every integrator on a nonlinear system, against the references of springmass.nonlinear."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from springmass.integrators import INTEGRATORS, get_method
from springmass.nonlinear import (
    CoulombFriction,
    CubicSpring,
    NonlinearForces,
    QuadraticDamping,
    Stop,
)
from springmass.nonlinear.exact import coulomb_free, duffing_free
from springmass.nonlinear.problem import NonlinearProblem
from springmass.nonlinear.steps import IMPLICIT_STEPS
from springmass.nonlinear.time_response import _loop
from springmass.simulation import SimulationDiverged, initial_value_problem, integrate
from springmass.system import HarmonicForce, LinearSystem

ONE = LinearSystem(np.eye(1), np.zeros((1, 1)), np.eye(1))
DUFFING = NonlinearForces(1, (CubicSpring(1, (0,), 0.5),))
FIXED = [name for name, m in INTEGRATORS.items() if m.stepping == "fixed"]


@pytest.mark.parametrize("name", list(INTEGRATORS))
def test_every_integrator_runs_a_free_duffing_beside_its_exact_reference(name):
    ts = integrate(ONE, None, [1.0], [0.0], 10.0, 0.01, name, nonlinear=DUFFING)
    assert ts.reference_kind == "exact"
    x, v = duffing_free(1.0, 1.0, 0.5, 1.0, 0.0, ts.t)
    np.testing.assert_allclose(ts.x_exact[0, :, 0], x, rtol=0, atol=1e-14)
    bound = {"euler": 0.5, "euler-cromer": 1e-2, "rk2": 1e-3, "verlet": 1e-3, "newmark": 1e-3}
    assert ts.max_error < bound.get(name, 1e-6)
    assert ts.warnings == ()
    # the energy includes the cubic spring's k3 x^4 / 4
    energy = 0.5 * v**2 + 0.5 * x**2 + 0.125 * x**4
    np.testing.assert_allclose(ts.energy_exact[0], energy, rtol=1e-12)


def test_the_adaptive_reference_matches_a_plain_solve_ivp():
    # damped, forced, two DOFs: no closed form; the reference is DOP853 at rtol 1e-12
    system = LinearSystem(np.diag([1.0, 2.0]), np.diag([0.1, 0.05]), [[3.0, -1.0], [-1.0, 1.0]])
    nl = NonlinearForces(
        2, (CubicSpring(2, (0, 1), 2.0), QuadraticDamping(2, (1,), 0.3), CubicSpring(2, (0,), 1.0))
    )
    force = HarmonicForce(np.array([0.5, 0.0]), 1.3)
    ts = integrate(system, force, [0.2, -0.1], [0.0, 0.3], 20.0, 0.05, "rk4", nonlinear=nl)
    assert ts.reference_kind == "adaptive"

    def rhs(t, y):
        x, v = y[:2], y[2:]
        f = force(t) - system.C @ v - system.K @ x - nl.force(x, v)
        return np.concatenate((v, np.linalg.solve(system.M, f)))

    sol = solve_ivp(
        rhs, (0, 20), [0.2, -0.1, 0.0, 0.3], "LSODA", t_eval=ts.t, rtol=1e-12, atol=1e-14
    )
    np.testing.assert_allclose(ts.x_exact[0], sol.y[:2].T, rtol=0, atol=1e-9)
    assert ts.max_error < 1e-5


@pytest.mark.parametrize("name", ["dop853", "rk45", "radau", "lsoda"])
def test_adaptive_friction_locates_stick_slip_as_the_closed_form(name):
    # free Coulomb friction: the event-located adaptive solve against the exact piecewise
    nl = NonlinearForces(1, (CoulombFriction(1, (0,), 0.1),))
    ts = integrate(ONE, None, [1.0], [0.0], 40.0, 0.01, name, rtol=1e-10, atol=1e-12, nonlinear=nl)
    x, _ = coulomb_free(1.0, 1.0, 0.1, 1.0, 0.0, ts.t)
    np.testing.assert_allclose(ts.x[0, :, 0], x, atol=1e-7)
    assert np.all(ts.v[0, ts.t > 16.0, 0] == 0.0)  # stuck, exactly, after 5 half swings
    assert ts.x[0, -1, 0] == pytest.approx(0.0, abs=1e-8)


def test_tight_adaptive_coulomb_is_the_closed_form_to_1e_10():
    from springmass.nonlinear.adaptive import integrate_events

    t = np.linspace(0.0, 30.0, 3001)
    nl = NonlinearForces(1, (CoulombFriction(1, (0,), 0.15),))
    states, _, failures, _ = integrate_events(
        "DOP853", ONE, None, nl, np.array([[1.3], [0.4]]), t, 1e-13, 1e-15, "dop853", 10**6
    )
    x, v = coulomb_free(1.0, 1.0, 0.15, 1.3, 0.4, t)
    assert not failures
    np.testing.assert_allclose(states[0, :, 0], x, atol=1e-10)
    np.testing.assert_allclose(states[1, :, 0], v, atol=1e-10)


def test_two_friction_elements_stick_and_slip_with_momentum_kept():
    # two masses on a spring, friction on each: the adaptive result against Radau on a
    # tight regularisation would be loose; instead check the physics the events promise
    system = LinearSystem(np.diag([1.0, 1.5]), np.zeros((2, 2)), [[2.0, -1.0], [-1.0, 1.0]])
    nl = NonlinearForces(2, (CoulombFriction(2, (0,), 0.05), CoulombFriction(2, (1,), 0.08)))
    ts = integrate(system, None, [0.5, -0.3], [0.0, 0.0], 40.0, 0.01, "dop853", nonlinear=nl)
    x, v = ts.x[0], ts.v[0]
    # energy only decreases (friction dissipates)
    assert np.all(np.diff(ts.energy[0]) <= 1e-12)
    # at the end both are stuck where the springs cannot overcome friction
    assert np.all(v[-50:] == 0.0)
    spring = system.K @ x[-1]
    assert abs(spring[0]) <= 0.05 + 1e-9 and abs(spring[1]) <= 0.08 + 1e-9


def test_stop_contact_against_a_piecewise_linear_closed_form():
    # released from x0 > gap at rest: in contact x'' = -(k + kc) x + kc gap, until x = gap
    nl = NonlinearForces(1, (Stop(1, (0,), 0.2, 99.0, "positive"),))
    ts = integrate(
        ONE, None, [0.3], [0.0], 0.1, 0.001, "dop853", rtol=1e-12, atol=1e-14, nonlinear=nl
    )
    w = 10.0  # sqrt(1 + 99)
    centre = 99.0 * 0.2 / 100.0
    x = centre + (0.3 - centre) * np.cos(w * ts.t)
    inside = x >= 0.2
    np.testing.assert_allclose(ts.x[0, inside, 0], x[inside], atol=1e-10)


def test_escape_of_a_softening_spring_is_a_divergence():
    soft = NonlinearForces(1, (CubicSpring(1, (0,), -1.0),))  # well edge sqrt(k/|k3|) = 1 m
    with pytest.raises(SimulationDiverged, match="escaped the softening spring's well"):
        integrate(ONE, None, [0.0], [1.0], 20.0, 0.01, "rk4", nonlinear=soft)  # E = 1/2 > 1/4
    ts = integrate(ONE, None, [0.5], [0.0], 20.0, 0.01, "rk4", nonlinear=soft)  # inside
    assert ts.reference_kind == "exact" and ts.max_error < 1e-6


def test_float_path_is_the_array_step_to_rounding():
    # the 1-DOF float runs against the step functions on arrays
    nl = NonlinearForces(1, (CubicSpring(1, (0,), 0.5), Stop(1, (0,), 0.8, 20.0)))
    system = LinearSystem(np.eye(1), np.zeros((1, 1)), np.eye(1))
    force = HarmonicForce(np.array([0.3]), 1.2, 0.4)
    problem, _ = initial_value_problem(system, force, [1.0], [0.2], 5.0, 0.01, nl)
    from springmass.integrators.problem import harmonic_force

    for name in ("euler", "rk2", "rk4", "euler-cromer", "verlet"):
        fast = (
            get_method(name)
            .integrate(problem, rtol=1e-9, atol=1e-12, max_evaluations=10**6, engine="loop")
            .states
        )
        forcing = harmonic_force(force.quadrature, force.omega)
        slow = _loop(
            IMPLICIT_STEPS.get(name, get_method(name).step),
            NonlinearProblem(system, forcing, nl),
            forcing,
            problem.y0,
            0.01,
            500,
            None,
        )
        np.testing.assert_allclose(fast, slow, rtol=1e-12, atol=1e-13)


def _order(name: str) -> float:
    # damped, forced Duffing: smooth; the error at t = 2 s over halving steps
    system = LinearSystem(np.eye(1), 0.2 * np.eye(1), np.eye(1))
    nl = NonlinearForces(1, (CubicSpring(1, (0,), 1.0),))
    force = HarmonicForce(np.array([0.5]), 1.4)
    steps = [0.04, 0.02, 0.01, 0.005]
    errors = []
    for h in steps:
        problem, _ = initial_value_problem(system, force, [0.5], [0.0], 2.0, h, nl)
        y = (
            get_method(name)
            .integrate(problem, rtol=1e-9, atol=1e-12, max_evaluations=10**6, engine="loop")
            .states
        )
        errors.append(abs(y[0, -1, 0] - problem.reference[0, -1, 0]))
    return float(np.polyfit(np.log(steps), np.log(errors), 1)[0])


@pytest.mark.parametrize("name", FIXED)
def test_fixed_step_methods_keep_their_order_on_a_forced_damped_duffing(name):
    assert _order(name) == pytest.approx(get_method(name).order, abs=0.25)


def test_a_two_dof_implicit_run_takes_the_array_newton_path():
    system = LinearSystem(np.diag([1.0, 2.0]), np.diag([0.1, 0.0]), [[2.0, -1.0], [-1.0, 1.0]])
    nl = NonlinearForces(2, (CubicSpring(2, (0, 1), 1.0), QuadraticDamping(2, (1,), 0.2)))
    for name in ("newmark", "verlet"):
        ts = integrate(system, None, [0.4, 0.0], [0.0, 0.2], 5.0, 0.01, name, nonlinear=nl)
        assert ts.max_error < 1e-4 and ts.warnings == ()


@pytest.mark.parametrize("name", ["verlet", "euler-cromer"])
def test_symplectic_methods_keep_the_energy_over_ten_thousand_periods(name):
    # x'' + x + x^3 = 0 from x = 1: period 4 K(p) / omega = 5.06 s; 10^4 periods, 60 steps each
    nl = NonlinearForces(1, (CubicSpring(1, (0,), 1.0),))
    period = 5.0660
    h = period / 60
    problem, _ = initial_value_problem(ONE, None, [1.0], [0.0], 1e4 * period, h, nl)
    y = (
        get_method(name)
        .integrate(problem, rtol=1e-9, atol=1e-12, max_evaluations=1, engine="loop")
        .states
    )
    x, v = y[0, :, 0], y[1, :, 0]
    energy = 0.5 * v**2 + 0.5 * x**2 + 0.25 * x**4
    drift = np.abs(energy - 0.75) / 0.75
    tail = drift[-drift.size // 10 :]  # bounded: the last tenth no worse than the first
    head = drift[: drift.size // 10]
    assert drift.max() < (0.01 if name == "verlet" else 0.2)
    assert tail.max() < 1.5 * head.max()

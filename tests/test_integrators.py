"""Fixed-step and adaptive methods: order, energy behaviour, loop and map agreement."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from springmass.integrators import INTEGRATORS, get_method
from springmass.integrators.tableaux import ButcherTableau
from springmass.simulation import integrate
from springmass.system import HarmonicForce, LinearSystem

FIXED = [m.name for m in INTEGRATORS.values() if m.stepping == "fixed"]
ADAPTIVE = [m.name for m in INTEGRATORS.values() if m.stepping == "adaptive"]

DAMPED = LinearSystem.single(1.0, 0.2, 1.01)
FORCE = HarmonicForce([1.0], 0.8, 0.3)


def fitted_order(name: str, h0: float = 0.1, halvings: int = 5) -> float:
    """Slope of log(max error) against log(step) over ``halvings`` halvings of ``h0``."""
    steps = h0 / 2.0 ** np.arange(halvings + 1)
    errors = [integrate(DAMPED, FORCE, [[1.0]], [[0.5]], 10.0, h, name).max_error for h in steps]
    return float(np.polyfit(np.log(steps), np.log(errors), 1)[0])


@pytest.mark.parametrize("name", FIXED)
def test_convergence_order_damped_forced(name):
    # rk4 starts coarser so that its finest step stays above rounding
    order = fitted_order(name, h0=0.4 if name == "rk4" else 0.1)
    assert abs(order - get_method(name).order) < 0.2, f"{name}: fitted order {order:.3f}"


UNDAMPED = LinearSystem.single(1.0, 0.0, 1.0)
PERIOD = 2 * np.pi


def energy_run(name):
    # 1000 periods at 100 steps per period
    ts = integrate(UNDAMPED, None, [[1.0]], [[0.0]], 1000 * PERIOD, PERIOD / 100, name)
    return ts.energy[0] / ts.energy[0, 0]


@pytest.mark.parametrize("name", ["euler-cromer", "verlet", "newmark"])
def test_energy_bounded_for_symplectic_and_newmark(name):
    relative = energy_run(name)
    assert np.max(np.abs(relative - 1)) < 0.05


def test_energy_grows_with_euler():
    relative = energy_run("euler")
    # forward Euler multiplies the energy by 1 + (w h)^2 every step
    h = PERIOD / 100
    np.testing.assert_allclose(relative[100], (1 + h * h) ** 100, rtol=1e-9)
    assert relative[-1] > 1e100


@pytest.mark.parametrize("name", FIXED)
def test_map_and_loop_give_the_same_numbers(name, paper_two_dof):
    force = HarmonicForce([2.0, 1.0], 0.5, 0.2)
    x0 = [[0.1, 0.0], [0.0, -0.3]]
    v0 = [[0.0, 0.2], [0.1, 0.0]]
    a = integrate(paper_two_dof, force, x0, v0, 50.0, 0.05, name, engine="map")
    b = integrate(paper_two_dof, force, x0, v0, 50.0, 0.05, name, engine="loop")
    scale = np.max(np.abs(b.x))
    np.testing.assert_allclose(a.x, b.x, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(a.v, b.v, rtol=0, atol=1e-12 * np.max(np.abs(b.v)))


def textbook_rk4(m, c, k, F, w, x0, v0, h, n):
    """A plain scalar RK4 loop, written independently of the package."""

    def f(t, x, v):
        return v, (F * np.cos(w * t) - c * v - k * x) / m

    xs, x, v, t = [x0], x0, v0, 0.0
    for _ in range(n):
        k1 = f(t, x, v)
        k2 = f(t + h / 2, x + h / 2 * k1[0], v + h / 2 * k1[1])
        k3 = f(t + h / 2, x + h / 2 * k2[0], v + h / 2 * k2[1])
        k4 = f(t + h, x + h * k3[0], v + h * k3[1])
        x += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        v += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        t = (len(xs)) * h
        xs.append(x)
    return np.array(xs)


def test_rk4_fast_path_is_the_textbook_method():
    ts = integrate(DAMPED, HarmonicForce([0.7], 1.3), [[1.0]], [[0.0]], 200.0, 0.01, "rk4")
    reference = textbook_rk4(1.0, 0.2, 1.01, 0.7, 1.3, 1.0, 0.0, 0.01, 20000)
    np.testing.assert_allclose(
        ts.x[0, :, 0], reference, rtol=0, atol=1e-12 * np.max(np.abs(reference))
    )


@pytest.mark.parametrize("name", ADAPTIVE)
@pytest.mark.parametrize("rtol", [1e-6, 1e-9])
def test_adaptive_reaches_tolerance(name, rtol):
    ts = integrate(DAMPED, FORCE, [[1.0]], [[0.5]], 30.0, 0.01, name, rtol=rtol, atol=rtol * 1e-3)
    scale = np.max(np.abs(ts.x_exact))
    # global error of a tolerance-controlled run: a small multiple of rtol times the scale
    assert ts.max_error < 20 * rtol * scale
    assert ts.evaluations > 0


def test_tableau_validates_itself():
    with pytest.raises(ValueError, match="`b` must sum to 1"):
        ButcherTableau(a=((0.0,),), b=(0.5,), c=(0.0,), order=1)
    with pytest.raises(ValueError, match="strictly lower triangular"):
        ButcherTableau(a=((1.0,),), b=(1.0,), c=(1.0,), order=1)


def test_unknown_method_lists_known_names():
    with pytest.raises(ValueError, match="unknown integrator 'rk5'; choose one of: euler"):
        get_method("rk5")


@pytest.mark.parametrize("name", FIXED)
def test_one_step_map_of_free_system_is_polynomial_or_rational(name):
    # the free map of euler is I + hA: a hand-derivable check of the extraction
    from springmass.integrators.fixed_step import one_step_map

    T = one_step_map(get_method(name).step, DAMPED, None, 0.1)
    A, _ = DAMPED.state_matrices()
    if name == "euler":
        np.testing.assert_allclose(T[:2, :2], np.eye(2) + 0.1 * A, rtol=0, atol=1e-15)
    if name == "rk4":
        hA = 0.1 * A
        R = np.eye(2) + hA + hA @ hA / 2 + hA @ hA @ hA / 6 + hA @ hA @ hA @ hA / 24
        np.testing.assert_allclose(T[:2, :2], R, rtol=0, atol=1e-15)
    np.testing.assert_allclose(T[2:, :2], 0.0)


def test_a_result_worse_than_the_motion_is_flagged():
    # forward Euler on an undamped oscillator grows without bound; it stays finite here,
    # so nothing diverges: the warning is what keeps it from being a silent wrong answer
    ts = integrate(UNDAMPED, None, [[1.0]], [[0.0]], 200.0, 0.1, "euler")
    assert np.all(np.isfinite(ts.x))
    (warning,) = [w for w in ts.warnings if "meaningless" in w]
    assert "euler's error" in warning and "unstable at every step" in warning
    ok = integrate(UNDAMPED, None, [[1.0]], [[0.0]], 200.0, 0.01, "rk4")
    assert not [w for w in ok.warnings if "meaningless" in w]


@pytest.mark.parametrize(
    ("method", "limit"), [("rk4", 2 * math.sqrt(2.0)), ("verlet", 2.0), ("euler-cromer", 2.0)]
)
def test_stable_step_of_a_free_free_chain_ignores_its_rigid_drift(method, limit):
    """Regression: the rigid-body drift is a Jordan block at eigenvalue 1 of the one-step
    map, returned by eigvals as 1 + O(sqrt(eps)), so every step looked unstable and the
    bisection stopped where that noise crossed 1e-12: 0.854 s for RK4 on this chain, whose
    limit is 2 sqrt(2) / omega_max = 1.633 s (omega_max = sqrt(3))."""
    from springmass.integrators.step_advice import largest_stable_step, spectral_radius

    system = LinearSystem.chain([1.0, 1.0, 1.0], [0.0, 1.0, 1.0])  # free-free: one rigid mode
    omega_max = math.sqrt(3.0)
    assert spectral_radius(method, system, 1e-3 / omega_max) <= 1 + 1e-12
    np.testing.assert_allclose(
        largest_stable_step(method, system, 5.0 / omega_max), limit / omega_max, rtol=1e-4
    )
    bounded = integrate(
        system, None, [[1.0, 0.0, 0.0]], [[0.0, 0.0, 0.0]], 1e4, 0.95 * limit / omega_max, method
    )
    assert np.max(np.abs(bounded.x)) < 10.0


def test_output_grid_holds_at_most_max_points_times():
    """Regression: MAX_POINTS limited the steps, so a run could hold MAX_POINTS + 1 times."""
    from springmass.simulation import MAX_POINTS, output_grid

    assert output_grid(MAX_POINTS - 1.0, 1.0)[0].size == MAX_POINTS
    with pytest.raises(ValueError, match=f"{MAX_POINTS + 1} output times"):
        output_grid(float(MAX_POINTS), 1.0)


# --- divergence: every method, beyond its stability limit, ends in SimulationDiverged --------
#
# Issue 9, item 11. References: the largest stable step of an explicit Runge-Kutta method on
# a mode ``s`` is the first h > 0 with |R(h s)| = 1 (R its stability polynomial); that of
# velocity Verlet and Euler-Cromer on an undamped mode is 2 / omega (trace 2 - (omega h)^2
# of a map of determinant 1). Beyond it the energy grows as rho^(2k) and overflows after
# about ln(DBL_MAX / E0) / (2 ln rho) steps.

LIGHT = LinearSystem.single(1.0, 0.1, 1.0)  # zeta = 0.05, omega_n = 1 rad/s
S_LIGHT = complex(-0.05, math.sqrt(1 - 0.05**2))  # its eigenvalue s [1/s]
STABILITY_POLYNOMIALS = {  # R(z) = sum_j c_j z^j
    "euler": [1.0, 1.0],
    "rk2": [1.0, 1.0, 0.5],
    "rk4": [1.0, 1.0, 1 / 2, 1 / 6, 1 / 24],
}


def rk_limit(name: str, s: complex) -> tuple[float, callable]:
    """First h > 0 with |R(h s)| = 1, and h -> |R(h s)|."""
    P = np.polynomial.Polynomial(
        np.array(STABILITY_POLYNOMIALS[name]) * s ** np.arange(len(STABILITY_POLYNOMIALS[name]))
    )
    Pc = np.polynomial.Polynomial(np.conj(P.coef))
    excess = (P * Pc).coef.real  # |R(h s)|^2 as a polynomial in real h
    excess[0] -= 1.0
    roots = np.polynomial.Polynomial(excess[1:]).roots()  # h = 0 divided out
    positive = [r.real for r in roots if abs(r.imag) < 1e-12 and r.real > 0]
    return min(positive), lambda h: abs(P(h))


def verlet_radius(omega_h: float) -> float:
    trace = 2.0 - omega_h**2
    return (abs(trace) + math.sqrt(trace * trace - 4.0)) / 2.0


def beyond_the_limit(name: str):
    """``(system, step, limit, rho)``: a step past ``name``'s stability limit."""
    if name in STABILITY_POLYNOMIALS:
        limit, radius = rk_limit(name, S_LIGHT)
        step = (1.03 if name == "rk4" else 1.5) * limit  # euler, rk2 grow slowly near it
        return LIGHT, float(step), float(limit), float(radius(step))
    step = 2.06  # the case: omega h = 2.06, 3% past the limit 2
    return UNDAMPED, step, 2.0, verlet_radius(step)


EXPLICIT = ["euler", "euler-cromer", "rk2", "rk4", "verlet"]
STABLE_AT_ANY_STEP = [name for name in INTEGRATORS if name not in EXPLICIT]


def test_the_explicit_and_the_stable_methods_are_every_method():
    assert sorted(EXPLICIT + STABLE_AT_ANY_STEP) == sorted(INTEGRATORS)
    assert all(get_method(n).stepping == "fixed" for n in EXPLICIT)


@pytest.mark.parametrize("engine", ["map", "loop"])
@pytest.mark.parametrize("name", EXPLICIT)
def test_beyond_its_stability_limit_a_method_diverges_cleanly(name, engine):
    """Regression: verlet reached scipy's lu_solve with an overflowed right-hand side
    ("ValueError: array must not contain infs or NaNs") instead of diverging."""
    from springmass.integrators.step_advice import largest_stable_step
    from springmass.simulation import SimulationDiverged

    system, step, limit, rho = beyond_the_limit(name)
    expected_steps = (math.log(np.finfo(float).max) - math.log(0.5)) / (2 * math.log(rho))
    duration = step * round(2 * expected_steps)
    with pytest.raises(SimulationDiverged, match=rf"^{name} diverged: .* at t = \S+ s; ") as info:
        integrate(system, None, [[1.0]], [[0.0]], duration, step, name, engine=engine)
    np.testing.assert_allclose(largest_stable_step(name, system, step), limit, rtol=1e-5)
    assert f"stable here only for step < {limit:.4g} s (step is {step:g} s)" in str(info.value)
    reached = info.value.time_reached / step
    assert reached == round(reached)
    assert abs(reached - expected_steps) < 0.02 * expected_steps + 10


@pytest.mark.parametrize("name", STABLE_AT_ANY_STEP)
def test_a_stable_method_at_a_huge_step_stays_finite(name):
    ts = integrate(LIGHT, None, [[1.0]], [[0.0]], 200.0, 10.0, name)  # omega h = 10
    assert np.all(np.isfinite(ts.x)) and np.all(np.isfinite(ts.v))
    if name == "newmark":  # the trapezoidal rule never adds energy to a damped system
        energy = ts.energy[0]
        assert np.all(np.diff(energy) <= 1e-12 * energy[0])


#: Newmark's undamped oscillator turns at omega_h = (2 / h) atan(omega h / 2), below omega:
#: forced there it resonates, its amplitude growing like t, while the true (detuned)
#: response stays bounded. At the largest magnitudes a scenario may hold, its energy then
#: overflows in about 2.8e4 s although the method is stable at the step.
DETUNED_STEP = 0.5
DETUNED = (
    LinearSystem.single(1e-100, 0.0, 1e-100),
    HarmonicForce([1e100], 4 * math.atan(DETUNED_STEP / 2)),
    30000.0,
)


@pytest.mark.parametrize("name", list(INTEGRATORS))
def test_no_method_raises_anything_but_divergence_at_the_largest_magnitudes(name):
    """Regression: radau raised scipy's ValueError when its arithmetic overflowed."""
    from springmass.simulation import SimulationDiverged

    system, force, duration = DETUNED
    try:
        ts = integrate(
            system, force, [[0.0]], [[0.0]], duration, DETUNED_STEP, name, max_evaluations=20000
        )
    except SimulationDiverged as exc:
        assert 0 < exc.time_reached < duration
        if name == "newmark":
            assert "newmark is stable at this step: the motion itself outgrows" in str(exc)
        else:
            assert name in EXPLICIT and f"{name} is unstable at every step" in str(exc)
        return
    assert name not in ("newmark", "euler", "rk2")
    solved = np.isfinite(ts.x[0, :, 0])
    assert solved[0] and np.all(solved[: np.argmin(solved)] if not solved.all() else solved)
    if not solved.all():  # an adaptive solver that gave up says so
        assert get_method(name).stepping == "adaptive"
        assert any(f"{name} failed" in w or f"{name} stopped" in w for w in ts.warnings)
    np.testing.assert_array_equal(np.isfinite(ts.energy[0]), solved)


@pytest.mark.parametrize("name", list(INTEGRATORS))
def test_an_unrepresentable_start_is_the_exact_solutions_overflow(name):
    from springmass.simulation import SimulationDiverged

    with pytest.raises(SimulationDiverged, match=r"exact solution overflows .* at t = 0 s"):
        integrate(UNDAMPED, None, [[1e200]], [[0.0]], 10.0, 0.1, name)


def scenario_text(name: str) -> str:
    """A scenario file: ``name`` past its stability limit, or (a method stable at any step)
    the detuned resonance at the largest magnitudes a file may hold."""
    if name in EXPLICIT:
        system, step, _, rho = beyond_the_limit(name)
        steps = round(2 * (math.log(np.finfo(float).max) - math.log(0.5)) / (2 * math.log(rho)))
        m, c, k = (float(a[0, 0]) for a in (system.M, system.C, system.K))
        force, x0, duration = "", 1.0, step * steps
    else:  # newmark needs the whole 3e4 s; the others' largest |x| comes within 3e3 s
        (m, c, k), step = (1e-100, 0.0, 1e-100), DETUNED_STEP
        force = f"forcing: {{amplitude: 1.0e+100, frequency: {DETUNED[1].omega!r}}}\n"
        x0, duration = 0.0, DETUNED[2] / (1 if name == "newmark" else 10)
    return (
        f"name: beyond\nsystem: {{mass: {m!r}, damping: {c!r}, stiffness: {k!r}}}\n{force}"
        f"initial: {{displacement: {x0!r}, velocity: 0.0}}\n"
        f"simulation: {{duration: {duration!r}, step: {step!r}, integrator: {name}, "
        "max_evaluations: 20000}\n"
    )


@pytest.mark.parametrize("name", list(INTEGRATORS))
def test_run_reports_every_methods_divergence_and_nothing_else(name, tmp_path):
    """Issue 9, item 11: `run` with verlet at omega h = 2.06 ended in "internal error"."""
    from typer.testing import CliRunner

    from springmass.cli import app

    path = tmp_path / "beyond.yaml"
    path.write_text(scenario_text(name))
    result = CliRunner().invoke(app, ["run", str(path), "--out", str(tmp_path / "out")])
    assert "internal error" not in result.output and "Traceback" not in result.output
    assert result.exception is None or isinstance(result.exception, SystemExit)
    if name in EXPLICIT or name == "newmark":
        assert result.exit_code == 1, result.output
        (line,) = [x for x in result.output.splitlines() if x.startswith("error: ")]
        assert re.match(rf"error: {name} diverged: .* at t = [0-9.e+]+ s; {name} is ", line)
        if name in EXPLICIT:
            _, step, limit, _ = beyond_the_limit(name)
            assert f"stable here only for step < {limit:.4g} s (step is {step:g} s)" in line
        else:
            assert "stable at this step: the motion itself outgrows double precision" in line
        assert not (tmp_path / "out" / "beyond").exists()
    else:
        assert result.exit_code == 0, result.output
        assert (tmp_path / "out" / "beyond" / "summary.json").is_file()


@pytest.mark.parametrize(("steps", "exit_code"), [(690, 0), (971, 1)])
def test_verlet_near_overflow_writes_figures_or_diverges(steps, exit_code, tmp_path):
    """Issue 9, item 11, at omega h = 2.06: 971 steps (2000 s) left a finite state of energy
    inf ("internal error (ValueError: Axis limits cannot be NaN or Inf)"); 690 steps, an
    energy of 1e292, ended in matplotlib's OverflowError on the log axis of its drift.
    The energy overflows after about 727 steps (see beyond_the_limit)."""
    from typer.testing import CliRunner

    from springmass.cli import app

    path = tmp_path / "verlet.yaml"
    path.write_text(
        "name: verlet\nsystem: {mass: 1.0, damping: 0.0, stiffness: 1.0}\n"
        "initial: {displacement: 1.0, velocity: 0.0}\n"
        f"simulation: {{duration: {2.06 * steps!r}, step: 2.06, integrator: verlet}}\n"
    )
    result = CliRunner().invoke(app, ["run", str(path), "--out", str(tmp_path / "out")])
    assert "internal error" not in result.output
    assert result.exit_code == exit_code, result.output
    if exit_code:
        assert "error: verlet diverged: the state overflowed at t = " in (result.output)
    else:
        assert "the numerical result is meaningless" in result.output
        assert (tmp_path / "out" / "verlet" / "energy.png").stat().st_size > 0

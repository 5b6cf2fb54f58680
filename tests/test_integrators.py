"""Fixed-step and adaptive methods: order, energy behaviour, loop and map agreement."""

from __future__ import annotations

import math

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
    from springmass.simulation import largest_stable_step, spectral_radius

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

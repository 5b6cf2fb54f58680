"""Advice on the step of a nonlinear run comes from the system as stiff as its motion
makes it (springmass.integrators.step_advice.stiffened)."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.integrators.step_advice import STIFFENED, largest_stable_step, stiffened
from springmass.nonlinear import CubicSpring, NonlinearForces, QuadraticDamping, Stop
from springmass.scenario import scenario_from_data
from springmass.simulation import SimulationDiverged, integrate
from springmass.system import LinearSystem

# x'' + x + 100 x^3 = 0 from x = 1: the tangent k + 3 k3 x^2 = 301 N/m at the turning points
ONE = LinearSystem.single(1.0, 0.0, 1.0)
HARD = NonlinearForces(1, (CubicSpring(1, (0,), 100.0),))
OMEGA_T = np.sqrt(301.0)


def test_the_tangent_of_each_element_at_its_stiffest_state():
    x = np.array([[-0.5], [1.0], [0.2]])
    v = np.array([[0.3], [-2.0], [0.0]])
    nl = NonlinearForces(
        1,
        (
            CubicSpring(1, (0,), 100.0),
            CubicSpring(1, (0,), -1.0),  # softening: stiffest at rest, adds nothing
            Stop(1, (0,), gap=0.8, stiffness=1e4, side="positive"),
            QuadraticDamping(1, (0,), 0.5),
        ),
    )
    t = stiffened(ONE, nl, x, v)
    assert t.K[0, 0] == pytest.approx(1.0 + 300.0 + 1e4, rel=1e-15)
    assert t.C[0, 0] == pytest.approx(2 * 0.5 * 2.0, rel=1e-15)
    # a stop never touched and a spring at rest add nothing: the system itself
    untouched = NonlinearForces(1, (Stop(1, (0,), gap=2.0, stiffness=1e4),))
    assert stiffened(ONE, untouched, x, v) is ONE


def test_a_step_stable_for_the_linear_system_diverges_with_the_stiffened_hint():
    """rk4 at h = 0.3 s is stable for omega_n = 1 (limit 2.83 s) but not for the stiffened
    17.35 rad/s (limit 2 sqrt(2) / 17.35 = 0.163 s): the hint names the stiffened limit."""
    assert largest_stable_step("rk4", ONE, 0.3) == 0.3
    limit = largest_stable_step("rk4", stiffened(ONE, HARD, [[1.0]], [[0.0]]), 0.3)
    assert limit * OMEGA_T == pytest.approx(2 * np.sqrt(2), rel=1e-5)  # RK4 on the imaginary axis
    with pytest.raises(SimulationDiverged) as info:
        integrate(ONE, None, [1.0], [0.0], 20.0, 0.3, "rk4", nonlinear=HARD)
    assert info.value.hint.startswith(f"rk4 is stable here only for step < {limit:.4g} s")


def test_a_coarse_step_for_the_stiffened_system_is_warned():
    """h = 0.05 s: 126 steps per linear period, 7.2 per stiffened one."""
    ts = integrate(ONE, None, [1.0], [0.0], 5.0, 0.05, "rk4", nonlinear=HARD)
    (warning,) = [w for w in ts.warnings if "steps per period" in w]
    per_period = 2 * np.pi / (OMEGA_T * 0.05)
    assert warning.startswith(
        f"step 0.05 s gives only {per_period:.1f} steps per period of the {STIFFENED} "
        f"({OMEGA_T:.4g} rad/s)"
    )
    linear = integrate(ONE, None, [1.0], [0.0], 5.0, 0.05, "rk4")
    assert linear.warnings == ()


def test_the_run_warnings_use_the_initial_states():
    data = {
        "system": {"mass": 1.0, "stiffness": 1.0},
        "nonlinear": [{"type": "cubic_spring", "dof": 1, "coefficient": 100.0}],
        "initial": {"displacement": [1.0], "velocity": [0.0]},
        "simulation": {"duration": 5.0, "step": 0.05, "integrator": "rk4"},
    }
    (warning,) = scenario_from_data(data, "t.yaml").run_warnings()
    assert "highest natural frequency of the system stiffened at the initial states" in warning
    assert f"({OMEGA_T:.4g} rad/s)" in warning

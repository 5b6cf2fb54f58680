"""The simulation entry point: its arguments checked by name, and runs at the extremes."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.simulation import SimulationDiverged, integrate
from springmass.system import HarmonicForce, LinearSystem

ONE = LinearSystem.single(1.0, 0.1, 1.0)


def test_a_free_mass_forced_very_slowly_for_very_long_is_exact():
    """Issue 9, item 9: OverflowError (an internal error) from the energy bound of the exact
    solution. x(t) = F (1 - cos wt) / (m w^2), v(t) = F sin(wt) / (m w), from rest."""
    w, duration, step = 1e-100, 1e100, 1e98
    free = LinearSystem.single(1.0, 0.0, 0.0)
    ts = integrate(free, HarmonicForce([1.0], w), [[0.0]], [[0.0]], duration, step, "exact")
    t = np.arange(101) * step
    np.testing.assert_allclose(ts.t, t, rtol=1e-15)
    np.testing.assert_allclose(ts.x[0, :, 0], (1 - np.cos(w * t)) / w**2, rtol=1e-12, atol=0)
    np.testing.assert_allclose(ts.v[0, :, 0], np.sin(w * t) / w, rtol=1e-12, atol=0)
    assert np.all(np.isfinite(ts.energy))


def test_an_energy_beyond_double_precision_is_a_divergence_not_an_overflow_error():
    with pytest.raises(SimulationDiverged, match=r"exact solution overflows .* at t = 0 s"):
        integrate(ONE, None, [[1e200]], [[0.0]], 1.0, 0.1, "rk4")


@pytest.mark.parametrize(
    ("changes", "match"),
    [
        ({"engine": "bogus"}, r"`engine` must be one of 'map', 'loop'; got 'bogus'"),
        ({"engine": None}, r"`engine` must be one of 'map', 'loop'; got None"),
        ({"rtol": -1}, r"`rtol` must be a finite number > 0; got -1"),
        ({"rtol": 0.0}, r"`rtol` must be a finite number > 0; got 0"),
        ({"rtol": "1e-6"}, r"`rtol` must hold real numbers; got '1e-6'"),
        ({"atol": float("nan")}, r"`atol` must be a finite number >= 0; got nan"),
        ({"atol": -1e-9}, r"`atol` must be a finite number >= 0; got -1e-09"),
        ({"atol": [1e-9, 1e-9]}, r"`atol` must be one number >= 0; got shape \(2,\)"),
        ({"max_evaluations": -5}, r"`max_evaluations` must be >= 1; got -5"),
        ({"max_evaluations": 1.5}, r"`max_evaluations` must be a whole number >= 1; got 1.5"),
        ({"max_evaluations": True}, r"`max_evaluations` must be a whole number >= 1; got True"),
        ({"integrator": 5}, r"`integrator` must be a method's name \(text\); got 5"),
        ({"integrator": ["rk4"]}, r"`integrator` must be a method's name \(text\)"),
        ({"integrator": "rk5"}, r"unknown integrator 'rk5'; choose one of: euler"),
        ({"duration": "1"}, r"`duration` must hold real numbers; got '1'"),
        ({"duration": float("inf")}, r"`duration` must be a finite number > 0; got inf"),
        ({"step": -0.1}, r"`step` must be a finite number > 0; got -0.1"),
        ({"step": True}, r"`step` must be a finite number > 0; got True"),
        ({"x0": [[[1.0]]]}, r"`x0` must have shape \(m, 1\) .*; got shape \(1, 1, 1\)"),
        ({"v0": np.zeros((2, 2, 1))}, r"`v0` must have shape \(m, 1\) .*; got shape \(2, 2, 1\)"),
        ({"x0": np.zeros((0, 1))}, r"`x0` must have shape \(m, 1\) .*; got shape \(0, 1\)"),
        ({"x0": [[1.0, 2.0]]}, r"`x0` must have shape \(m, 1\) .*; got shape \(1, 2\)"),
        ({"x0": [[np.nan]]}, r"`x0` must contain only finite numbers"),
        ({"v0": [[np.inf]]}, r"`v0` must contain only finite numbers"),
        ({"x0": "a"}, r"`x0` must hold real numbers; got 'a'"),
        ({"x0": [[1.0], [2.0]]}, r"`x0` and `v0` must have the same shape; got \(2, 1\) and"),
        ({"system": [[1.0]]}, r"`system` must be a LinearSystem .*; got list"),
        ({"force": 3.0}, r"`force` must be a HarmonicForce or None; got float"),
        ({"force": HarmonicForce([1.0, 1.0], 1.0)}, r"force `amplitude` must have 1 entries"),
    ],
)
def test_invalid_arguments_are_named(changes, match):
    """Issue 9, item 9: `engine="bogus"` and `rtol=-1` were accepted, a 3-D `x0` gave
    numpy's own error, a NaN `atol` hung the adaptive solver."""
    arguments = {
        "system": ONE,
        "force": None,
        "x0": [[1.0]],
        "v0": [[0.0]],
        "duration": 1.0,
        "step": 0.1,
        "integrator": "rk45" if "atol" in changes or "rtol" in changes else "rk4",
    }
    arguments.update(changes)
    with pytest.raises(ValueError, match=match):
        integrate(**arguments)


def test_one_initial_state_may_be_a_vector():
    a = integrate(ONE, None, [1.0], [0.0], 1.0, 0.1)
    b = integrate(ONE, None, [[1.0]], [[0.0]], 1.0, 0.1)
    np.testing.assert_array_equal(a.x, b.x)
    assert a.x.shape == (1, 11, 1)


# --- warnings at a stable step that is too coarse for the forcing (Issue 9, item 16) --------
#
# A 1 rad/s oscillator forced at 50 rad/s: the forcing is the fastest motion of the run,
# 2 pi / (50 h) steps per period (1.26 at h = 0.1 s); 20 steps of it need h <= 2 pi / 1000.
# Before: no coarse-step warning (only the natural frequency was counted), and the hint said
# "rk4 is stable here only for step < 0.1 s (step is 0.1 s)", or "outgrows double precision".

RK4 = np.polynomial.Polynomial([1.0, 1.0, 1 / 2, 1 / 6, 1 / 24])  # R(z) of classical RK4


@pytest.mark.parametrize("step", [0.1, 0.2])
def test_a_stable_step_too_coarse_for_the_forcing_says_so(step):
    from springmass.integrators.step_advice import coarse_step_warning

    system = LinearSystem.single(1.0, 0.0, 1.0)  # s = +-i rad/s
    assert abs(RK4(1j * step)) <= 1.0  # the step is stable: |R(h s)| <= 1
    ts = integrate(system, HarmonicForce([1.0], 50.0), [[0.0]], [[0.0]], 10.0, step, "rk4")
    per_period = f"{2 * np.pi / (50.0 * step):.1f}"
    coarse = (
        f"step {step:g} s gives only {per_period} steps per period of the forcing frequency "
        "(50 rad/s); use step <= 0.00628 s for accurate results"
    )
    assert ts.warnings[0] == coarse
    assert coarse_step_warning(1.0, step, "rk4", 50.0) == coarse
    (meaningless,) = ts.warnings[1:]
    assert meaningless.endswith(
        "the numerical result is meaningless; rk4 is stable at this step, but step "
        f"{step:g} s is too coarse for the forcing frequency (50 rad/s, {per_period} steps "
        "per period); use step <= 0.00628 s"
    )
    assert not any("stable here only" in w or "double precision" in w for w in ts.warnings)


def test_the_step_the_hint_gives_resolves_the_forcing():
    """At the step the warnings give (20 steps per forcing period), rk4's error is a small
    part of the motion: the advice is true."""
    system = LinearSystem.single(1.0, 0.0, 1.0)
    ts = integrate(system, HarmonicForce([1.0], 50.0), [[0.0]], [[0.0]], 10.0, 0.00625, "rk4")
    assert ts.warnings == ()
    assert ts.max_error < 1e-2 * np.max(np.abs(ts.x_exact))


def test_the_coarse_step_warning_names_the_faster_of_mode_and_forcing():
    from springmass.integrators.step_advice import coarse_step_warning

    natural = (
        "step 0.5 s gives only 6.3 steps per period of the highest natural frequency "
        "(2 rad/s); use step <= 0.157 s for accurate results"
    )
    assert coarse_step_warning(2.0, 0.5, "rk4") == natural
    assert coarse_step_warning(2.0, 0.5, "rk4", 1.5) == natural  # slower forcing: the mode
    assert coarse_step_warning(2.0, 0.5, "rk45", 4.0) == (
        "step 0.5 s gives only 3.1 steps per period of the forcing frequency (4 rad/s); "
        "use step <= 0.0785 s for the output (CSV, plots) to resolve the motion"
    )
    assert coarse_step_warning(0.0, 0.5, "rk4", 0.0) is None  # a free mass under a static load
    assert coarse_step_warning(1.0, 0.01, "rk4", 10.0) is None  # 62.8 steps per period


def test_a_stable_resolved_step_that_drifts_blames_truncation_not_precision():
    """rk4 at 20.9 steps per period for 4,775 periods: stable (|R(0.3 i)| < 1) and resolved,
    its phase error of (omega h)^5 / 120 a step adds up to more than the motion. Before: the
    hint said the motion "outgrows double precision" (|x| <= 1 m here) and to rescale."""
    system = LinearSystem.single(1.0, 0.0, 1.0)
    assert abs(RK4(0.3j)) < 1.0
    ts = integrate(system, None, [[1.0]], [[0.0]], 30000.0, 0.3, "rk4")
    (warning,) = ts.warnings
    assert warning.endswith(
        "the numerical result is meaningless; rk4 is stable at this step; the error is its "
        "truncation error accumulated over the run: use a smaller step, or exact"
    )
    assert np.max(np.abs(ts.x_exact)) == pytest.approx(1.0, abs=1e-12)

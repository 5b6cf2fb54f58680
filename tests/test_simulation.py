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

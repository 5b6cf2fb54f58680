"""``simulation.modes: K``: a scenario's run by mode superposition, against its exact run."""

from __future__ import annotations

import numpy as np
import pytest

import springmass
from springmass.errors import ConfigError
from springmass.scenario import load_scenario

CHAIN = """
system:
  chain:
    masses: [1, 2, 1.5, 1]
    springs: [100, 150, 120, 80]
    dampers: [0.5, 0.1, 0.2, 0.3]
forcing: {forcing}
initial: {{displacement: [0.01, 0, 0, -0.02], velocity: [0, 0.1, 0, 0]}}
simulation: {{duration: 3.0, step: 0.01, modes: {modes}}}
"""


def scenario(tmp_path, modes, forcing="{amplitude: [1, 0, 0, 2], frequency: 6.0}"):
    path = tmp_path / "s.yaml"
    path.write_text(CHAIN.format(modes=modes, forcing=forcing))
    return load_scenario(path)


def test_every_mode_equals_the_exact_run(tmp_path):
    ts = springmass.simulate(scenario(tmp_path, 4))
    assert ts.integrator == "modal superposition of 4 of 4 modes (exact per mode)"
    assert ts.max_error < 1e-12 * float(np.max(np.abs(ts.x_exact)))
    assert ts.evaluations == 0


def test_fewer_modes_state_their_truncation_error(tmp_path):
    one, three = (springmass.simulate(scenario(tmp_path, k)) for k in (1, 3))
    assert 0 < three.max_error < one.max_error
    np.testing.assert_array_equal(one.x_exact, three.x_exact)


def test_step_load_and_the_shipped_fe_beam():
    ts = springmass.simulate(load_scenario("configs/fe-beam.yaml"))
    assert ts.integrator.startswith("modal superposition of 12 of 48 modes")
    assert 0 < ts.max_error < 0.05 * float(np.max(np.abs(ts.x_exact)))


@pytest.mark.parametrize(
    "modes, forcing, match",
    [
        (
            5,
            "{amplitude: [1, 0, 0, 2], frequency: 6.0}",
            r"\[simulation -> modes\] \(5\) must "
            "be at most the system's 4 modes",
        ),
        (
            2,
            "{type: chirp, amplitude: [1, 0, 0, 0], start_frequency: 1, stop_frequency: 5, "
            "sweep_duration: 3.0}",
            r"\[simulation -> modes\] needs a load with an exact",
        ),
        (0, "{amplitude: [1, 0, 0, 2], frequency: 6.0}", r"\[simulation -> modes\]"),
    ],
)
def test_refusals(tmp_path, modes, forcing, match):
    with pytest.raises(ConfigError, match=match):
        scenario(tmp_path, modes, forcing)

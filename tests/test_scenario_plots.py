"""``plots:``: each key checked by name, the checks against the system, and the options
the case carries."""

from __future__ import annotations

from pathlib import Path

import pytest

from springmass.errors import ConfigError
from springmass.output.plot_options import DEFAULT_PLOTS
from springmass.scenario import load_scenario, scenario_from_data
from springmass.scenario.overrides import parse_override

CONFIGS = Path(__file__).parent.parent / "configs"

RUN = {
    "system": {"chain": {"masses": [1.0, 1.0], "springs": [1.0, 1.0], "dampers": [0.1, 0.1]}},
    "initial": {"displacement": [1.0, 0.0]},
    "simulation": {"duration": 10.0, "step": 0.01},
}
SWEEP = {
    "system": {"chain": {"masses": [1.0, 1.0], "springs": [1.0, 1.0], "dampers": [0.1, 0.1]}},
    "forcing": {"amplitude": [1.0, 0.0]},
    "sweep": {"frequency": {"start": 0.1, "stop": 3.0, "points": 50}},
}


def _case(data, plots):
    return scenario_from_data({**data, "plots": plots}, "p.yaml").case.plots


def test_without_plots_the_options_are_the_defaults():
    assert scenario_from_data(RUN, "p.yaml").case.plots == DEFAULT_PLOTS


def test_every_key_reaches_the_options():
    options = _case(
        RUN,
        {
            "format": "svg",
            "dpi": 200,
            "figures": ["displacement", "energy"],
            "dofs": [2],
            "time_range": [1, 20],
            "x_scale": "log",
            "y_scale": "linear",
            "size": [8, 5],
        },
    )
    assert options.formats == ("svg",)
    assert (options.dpi, options.figures, options.dofs) == (200, ("displacement", "energy"), (2,))
    assert options.time_range == (1.0, 10.0)  # cut at the run's end
    assert (options.x_scale, options.y_scale, options.size) == ("log", "linear", (8.0, 5.0))
    sweep = _case(SWEEP, {"phase": "wrapped", "frequency_range": [0.5, 2.0], "format": ["png"]})
    assert sweep.phase == "wrapped" and sweep.frequency_range == (0.5, 2.0)
    assert sweep.reference == pytest.approx(0.6180339887, rel=1e-9)  # the lowest mode


@pytest.mark.parametrize(
    "plots, match",
    [
        (
            {"format": "jpg"},
            r"\[plots -> format\] 'jpg' is no figure format; choose from png, svg, pdf",
        ),
        ({"format": ["png", "png"]}, r"\[plots -> format\] lists a format twice"),
        ({"dpi": 5}, r"\[plots -> dpi\] .*30"),
        ({"dpi": 1000}, r"\[plots -> dpi\] gives PNGs of 16,000 x 10,000 .* lower dpi or size"),
        ({"size": [2, 2]}, r"\[plots -> size\] must be \[width, height\] in inches from \[6, 4\]"),
        (
            {"size": [6]},
            r"\[plots -> size\] must be \[width, height\] in inches, two numbers from "
            r"\[6, 4\] to \[60, 40\]; got \[6\]",
        ),
        ({"size": [8, -5]}, r"\[plots -> size\] must be .*; got \[8, -5\]"),
        ({"figures": []}, r"\[plots -> figures\] names no figure; leave `figures` out"),
        (
            {"time_range": [float("nan"), 1.0]},
            r"\[plots -> time_range\] must be two finite numbers \[low, high\], not \[nan, 1.0\]",
        ),
        ({"dofs": [3]}, r"\[plots -> dofs\] names DOF 3, but the system has 2 DOF"),
        ({"dofs": [1, 1]}, r"\[plots -> dofs\] lists a DOF twice"),
        (
            {"figures": ["sweep_amplitude"]},
            r"\[plots -> figures\] 'sweep_amplitude' is no figure of this scenario; "
            r"choose from mode_shapes, displacement",
        ),
        (
            {"time_range": [20, 30]},
            r"\[plots -> time_range\] starts at 20 s, at or after the run's end at 10 s",
        ),
        ({"time_range": [2, 1]}, r"\[plots -> time_range\] must rise"),
        ({"x_scale": "logarithmic"}, r"\[plots -> x_scale\]"),
        ({"phase": "unwrapped"}, r"\[plots -> phase\]"),
        ({"colour": "red"}, r"\[plots -> colour\]"),
    ],
)
def test_invalid_values_are_refused_by_name(plots, match):
    with pytest.raises(ConfigError, match=match):
        scenario_from_data({**RUN, "plots": plots}, "p.yaml")


def test_a_frequency_range_outside_the_sweep_is_refused():
    with pytest.raises(
        ConfigError,
        match=r"\[plots -> frequency_range\] \[100, 200\] rad/s misses the sweep's 0.1 to 3",
    ):
        scenario_from_data({**SWEEP, "plots": {"frequency_range": [100, 200]}}, "p.yaml")


def test_dofs_outside_the_sweeps_are_refused():
    data = {**SWEEP, "sweep": {**SWEEP["sweep"], "dofs": [1]}}
    with pytest.raises(ConfigError, match=r"\[plots -> dofs\] names DOF 2, which the sweep"):
        scenario_from_data({**data, "plots": {"dofs": [2]}}, "p.yaml")


def test_the_command_line_wins_over_the_file_and_is_named(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text(
        "system: {mass: 1, stiffness: 1}\ninitial: {displacement: 1}\n"
        "simulation: {duration: 1, step: 0.1}\nplots: {format: pdf, dpi: 300}\n"
    )
    from springmass.scenario.overrides import Override

    flag = Override("plots.format", ["svg"], "plots.format=['svg']", flag="--format svg")
    scenario = load_scenario(path, overrides=(flag, parse_override("plots.dpi=150")))
    assert scenario.case.plots.formats == ("svg",) and scenario.case.plots.dpi == 150
    bad = Override("plots.format", ["gif"], "plots.format=['gif']", flag="--format gif")
    with pytest.raises(ConfigError, match=r"--format gif: \[plots -> format\] 'gif' is no"):
        load_scenario(path, overrides=(bad,))

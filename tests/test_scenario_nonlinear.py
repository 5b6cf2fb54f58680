"""``nonlinear:`` and ``simulation.poincare``: the YAML contract, its refusals and warnings,
and what a run writes."""

from __future__ import annotations

import json

import numpy as np
import pytest

from springmass.app.run import run, simulate
from springmass.errors import ConfigError
from springmass.nonlinear import CoulombFriction, CubicSpring, QuadraticDamping, Stop
from springmass.scenario import scenario_from_data

CHAIN = {"mass": [[1, 0], [0, 2]], "stiffness": [[3, -1], [-1, 1]]}
SIM = {"duration": 2.0, "step": 0.01}


def build(nonlinear, system=CHAIN, simulation=SIM, **sections):
    data = {"system": system, "nonlinear": nonlinear, **sections}
    if simulation is not None:
        data["simulation"] = dict(simulation)
    data.setdefault("initial", {"displacement": [0.1, 0.0]} if system is CHAIN else {})
    return scenario_from_data(data, "test.yaml")


def problems(nonlinear, **kwargs) -> str:
    with pytest.raises(ConfigError) as info:
        build(nonlinear, **kwargs)
    return str(info.value)


def test_each_type_builds_its_element():
    scenario = build(
        [
            {"type": "cubic_spring", "between": [1, 2], "coefficient": 0.5},
            {"type": "quadratic_damping", "dof": 2, "coefficient": 0.1},
            {"type": "coulomb_friction", "dof": 1, "force": 0.2},
            {"type": "stop", "dof": 1, "gap": 0.01, "stiffness": 1.0e6, "side": "negative"},
            {"type": "stop", "dof": 2, "gap": 0.0, "stiffness": 10.0},
        ]
    )
    cubic, quad, friction, stop, default = scenario.case.nonlinear.elements
    assert cubic == CubicSpring(2, (0, 1), 0.5)
    assert quad == QuadraticDamping(2, (1,), 0.1)
    assert friction == CoulombFriction(2, (0,), 0.2)
    assert stop == Stop(2, (0,), 0.01, 1.0e6, "negative")
    assert default.side == "both"
    assert scenario.case.nonlinear_warnings == ()


@pytest.mark.parametrize(
    "element, message",
    [
        ({"type": "cubic_spring", "coefficient": 1.0}, "give exactly one of dof: i"),
        (
            {"type": "cubic_spring", "dof": 1, "between": [1, 2], "coefficient": 1.0},
            "both given",
        ),
        ({"type": "cubic_spring", "dof": 1}, r"coefficient\] is required by a cubic_spring"),
        ({"type": "stop", "dof": 1, "gap": 0.1}, r"stiffness\] is required by a stop \(in N/m\)"),
        ({"type": "coulomb_friction", "dof": 1, "force": 0.0}, r"force\] must be > 0"),
        ({"type": "coulomb_friction", "dof": 1, "force": 1, "gap": 0.1}, "not a parameter"),
        ({"type": "quadratic_damping", "dof": 1, "coefficient": -1.0}, "must be >= 0"),
        ({"type": "stop", "dof": 1, "gap": -0.1, "stiffness": 1.0}, r"gap\] must be >= 0"),
        ({"type": "stop", "dof": 1, "gap": 0.1, "stiffness": 1.0, "side": "up"}, "side"),
        (
            {"type": "cubic_spring", "dof": 3, "coefficient": 1.0},
            "names DOF 3, but the system has 2",
        ),
        ({"type": "cubic_spring", "between": [2, 2], "coefficient": 1.0}, "two different DOFs"),
        ({"type": "spring", "dof": 1, "coefficient": 1.0}, r"\[nonlinear -> 0 -> type\]"),
        ({"type": "cubic_spring", "dof": 1, "coefficient": "1 N/m^3"}, "coefficient"),
    ],
)
def test_refusals_name_the_element_and_field(element, message):
    text = problems([element])
    assert "test.yaml" in text and "nonlinear -> 0" in text
    assert len(text.splitlines()) >= 1
    import re

    assert re.search(message, text), text


def test_an_empty_list_is_refused():
    assert "nonlinear" in problems([])


def test_softening_is_accepted_with_a_warning_of_its_well():
    scenario = build(
        [{"type": "cubic_spring", "dof": 1, "coefficient": -4.0}],
        system={"mass": 1.0, "stiffness": 1.0},
    )
    (warning,) = scenario.case.nonlinear_warnings
    assert "softening" in warning and "sqrt(k/|k3|) = 0.5 m escapes" in warning
    assert warning in scenario.run_warnings()
    assert warning in simulate(scenario).warnings


def test_a_run_that_escapes_is_reported_like_a_divergence():
    from springmass.simulation import SimulationDiverged

    scenario = build(
        [{"type": "cubic_spring", "dof": 1, "coefficient": -1.0}],
        system={"mass": 1.0, "stiffness": 1.0},
        initial={"displacement": 0.0, "velocity": 1.0},
        simulation={"duration": 20.0, "step": 0.01},
    )
    with pytest.raises(SimulationDiverged, match="escaped the softening spring's well"):
        simulate(scenario)


def test_a_nonlinear_sweep_of_chosen_dofs_is_refused_in_one_line():
    """A nonlinear sweep runs (tests/test_app_nonlinear_sweep.py) but solves every DOF."""
    text = problems(
        [{"type": "cubic_spring", "dof": 1, "coefficient": 1.0}],
        forcing={"amplitude": [1.0, 0.0], "frequency": 1.0},
        sweep={"ratio": {"start": 0.5, "stop": 2.0, "points": 50}, "dofs": [1]},
    )
    (line,) = [x for x in text.splitlines() if "sweep" in x]
    assert "sweep -> dofs" in line and "solves and writes every DOF" in line


@pytest.mark.parametrize(
    "simulation, forcing, message",
    [
        ({"duration": 20.0, "step": 0.01, "poincare": {}}, None, "needs a periodic forcing"),
        (
            {"duration": 20.0, "step": 0.01, "poincare": {}},
            {"amplitude": [1.0], "frequency": 1.0},
            r"step\] must divide the forcing period 6.283185307179586 s .*use step: "
            r"0.010005",
        ),
        (
            {"duration": 12.0, "step": 0.6283185307179586, "poincare": {"transient_periods": 2}},
            {"amplitude": [1.0], "frequency": 1.0},
            "leaves no period of the run",
        ),
    ],
)
def test_poincare_refusals(simulation, forcing, message):
    import re

    extra = {"forcing": forcing} if forcing else {}
    text = problems(
        [{"type": "cubic_spring", "dof": 1, "coefficient": 1.0}],
        system={"mass": 1.0, "stiffness": 1.0},
        simulation=simulation,
        **extra,
    )
    assert re.search(message, text), text


def test_run_writes_the_section_and_the_summary(tmp_path):
    scenario = build(
        [{"type": "cubic_spring", "dof": 1, "coefficient": 1.0}],
        system={"mass": 1.0, "stiffness": 1.0, "damping": 0.2},
        forcing={"amplitude": [0.3], "frequency": 1.0},
        simulation={
            "duration": 60 * np.pi,
            "step": np.pi / 50,
            "poincare": {"transient_periods": 20},
        },
    )
    paths = run(scenario, tmp_path)
    names = {p.name for p in paths}
    assert {"poincare.csv", "poincare.png", "timeseries.csv"} <= names
    summary = json.loads((tmp_path / scenario.name / "summary.json").read_text())
    assert summary["nonlinear"] == [{"type": "cubic_spring", "dofs": [1], "coefficient": 1.0}]
    section = summary["poincare"]
    assert section["points"] == 10 and section["distinct_points"] == [1]
    rows = (tmp_path / scenario.name / "poincare.csv").read_text().splitlines()
    assert rows[0] == "period,t,x1,v1,x1_exact,v1_exact,initial"
    assert len(rows) == 11 and rows[1].startswith("21,")


def test_compare_runs_the_nonlinear_system():
    from springmass.app.compare import compare_scenario
    from springmass.nonlinear.exact import duffing_free

    scenario = build(
        [{"type": "cubic_spring", "dof": 1, "coefficient": 2.0}],
        system={"mass": 1.0, "stiffness": 1.0},
        initial={"displacement": 1.0},
        simulation={"duration": 5.0, "step": 0.01},
    )
    c = compare_scenario(scenario, ["rk4", "dop853"], steps=[0.02, 0.01], repeats=1)
    x, _ = duffing_free(1.0, 1.0, 2.0, 1.0, 0.0, np.arange(501) * 0.01)
    for method in c.methods:
        assert method.run.reference_kind == "exact"
        np.testing.assert_allclose(method.run.x_exact[0, :, 0], x, atol=1e-13)
        np.testing.assert_allclose(method.run.x[0, :, 0], x, atol=1e-6)


def test_a_base_excited_run_with_nonlinear_springs_writes_the_true_absolute_acceleration(
    tmp_path,
):
    """a_abs = M^-1 (f - C z' - K z - f_nl(z, z')): the cubic spring pushes the mass too
    (found at merge: the linear formula left it out); friction under base: is refused."""
    from springmass.app.run import run

    one = {"mass": 1.0, "stiffness": 4.0, "damping": 0.1}
    cubic = [{"type": "cubic_spring", "dof": 1, "coefficient": 50.0}]
    ground = {"acceleration": {"type": "harmonic", "amplitude": 2.0, "frequency": 3.0}}
    s = build(cubic, system=one, base=ground, initial={"displacement": 0.0})
    run(s, tmp_path)
    data = np.loadtxt(tmp_path / s.name / "timeseries.csv", delimiter=",", skiprows=1)
    header = (tmp_path / s.name / "timeseries.csv").read_text().splitlines()[0].split(",")
    col = {h: data[:, i] for i, h in enumerate(header)}
    z, v = col["x1"], col["v1"]
    expected = -(0.1 * v + 4.0 * z + 50.0 * z**3)
    np.testing.assert_allclose(col["a1_abs"], expected, rtol=1e-12, atol=1e-12)
    friction = [{"type": "coulomb_friction", "dof": 1, "force": 0.2}]
    with pytest.raises(ConfigError, match=r"coulomb_friction under `base:` is not supported"):
        build(friction, system=one, base=ground, initial={"displacement": 0.0})


def test_mode_superposition_of_a_nonlinear_system_is_refused():
    """Regression (found at merge): simulation.modes ran the linear modes and called the
    linear exact run its reference, silently dropping the cubic spring."""
    with pytest.raises(
        ConfigError, match=r"\[simulation -> modes\] superposes the modes of a linear"
    ):
        build(
            [{"type": "cubic_spring", "dof": 1, "coefficient": 1.0}],
            simulation={**SIM, "modes": 1},
        )

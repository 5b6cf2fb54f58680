"""``--set KEY=VALUE`` in the scenario package: parsing, setting, and whom a problem names."""

from __future__ import annotations

import pytest

from springmass.errors import ConfigError, Problem
from springmass.scenario import load_scenario
from springmass.scenario.overrides import (
    apply_overrides,
    attributed,
    parse_override,
    path_parts,
    set_field,
)

TEXT = """\
system: {mass: 1, stiffness: 4}
forcing: [{type: step, amplitude: 1}, {type: impulse, magnitude: 2}]
simulation: {duration: 1, step: 0.01}
"""


@pytest.mark.parametrize(
    ("text", "path", "value"),
    [
        ("system.mass=2", "system.mass", 2),
        ("system.mass=010", "system.mass", 10),  # YAML 1.2, decimal: as in a file
        ("simulation.rtol=1e-6", "simulation.rtol", 1e-6),
        ("simulation.integrator=rk4", "simulation.integrator", "rk4"),
        ("forcing.0.amplitude=[1, 2]", "forcing.0.amplitude", [1, 2]),
        ("title=a = b", "title", "a = b"),  # the first '=' splits
        ("study=null", "study", None),
        ("name=0x10", "name", "0x10"),  # text, as a file reads it
    ],
)
def test_values_are_read_as_yaml_by_the_scenario_reader(text, path, value):
    override = parse_override(text)
    assert (override.path, override.value, override.option) == (path, value, f"--set {text}")


def test_set_field_creates_mappings_and_indexes_lists():
    data = {"forcing": [{"amplitude": 1}]}
    assert set_field(data, "forcing.0.phase", 30, verb="set") is None
    assert set_field(data, "system.chain.masses", [1, 2], verb="set") is None
    assert data == {
        "forcing": [{"amplitude": 1, "phase": 30}],
        "system": {"chain": {"masses": [1, 2]}},
    }
    assert set_field(data, "forcing.1.phase", 0, verb="set") == (
        "forcing.1: there is no list entry 1 to set"
    )
    assert path_parts("forcing.0.amplitude") == ("forcing", 0, "amplitude")


def test_a_problem_names_the_override_at_under_or_above_it():
    (override,) = apply_overrides({"system": {"mass": 1}}, [parse_override("forcing.phase=3")], "f")
    assert override.root == ("forcing",)  # it made forcing: the problems under it are its
    under = attributed(Problem(("forcing", "amplitude"), "is required", 4), [override])
    assert (under.option, under.line) == ("--set forcing.phase=3", None)
    (override,) = apply_overrides({"forcing": {}}, [parse_override("forcing.phase=3")], "f")
    above = attributed(Problem(("forcing",), "give one frequency", 2), [override])
    assert (above.option, above.line) == ("--set forcing.phase=3", 2)  # the file's line
    other = attributed(Problem(("system", "mass"), "must be > 0", 1), [override])
    assert other == Problem(("system", "mass"), "must be > 0", 1)


def test_load_scenario_with_overrides(tmp_path):
    path = tmp_path / "case.yaml"
    path.write_text(TEXT)
    scenario = load_scenario(path, [parse_override("forcing.1.magnitude=5")])
    assert scenario.forcing[1].magnitude == [5.0]
    assert [o.text for o in scenario.overrides] == ["forcing.1.magnitude=5"]
    assert load_scenario(path).overrides == ()
    with pytest.raises(
        ConfigError, match=r"case.yaml: --set forcing.1.at=-1: \[forcing -> 1 -> at\] must be >= 0"
    ):
        load_scenario(path, [parse_override("forcing.1.at=-1")])

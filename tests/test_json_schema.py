"""The JSON Schema of a scenario file: shipped, equal to ``springmass schema``, and honest
(every file the loader accepts passes it; text for a number, unknown keys and names fail)."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest
from cli_runner import invoke

from springmass.errors import ConfigError
from springmass.scenario import scenario_from_data
from springmass.scenario.json_schema import SHIPPED, scenario_schema
from springmass.scenario.yaml_reader import parse

ROOT = Path(__file__).parent.parent
CONFIGS = sorted((ROOT / "configs").glob("*.yaml"))
FIRST_LINE = "# yaml-language-server: $schema=../schema/springmass.schema.json"


@pytest.fixture(scope="module")
def validator():
    schema = json.loads((ROOT / SHIPPED).read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def test_the_shipped_schema_is_what_springmass_schema_prints():
    result = invoke("schema")
    assert result.exit_code == 0, result.output
    assert result.output == (ROOT / SHIPPED).read_text(encoding="utf-8")
    assert json.loads(result.output) == scenario_schema()


def test_the_schema_has_no_field_that_takes_anything():
    """A validator of the models' own (the number rules) gives pydantic no schema to derive:
    each must state its own, else the field would accept anything (``{}``)."""
    text = json.dumps(scenario_schema())
    assert "{}" not in text


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.name)
def test_every_shipped_config_names_the_schema_and_passes_it(path, validator):
    text = path.read_text(encoding="utf-8")
    assert text.splitlines()[0] == FIRST_LINE
    data, _ = parse(text, str(path))
    errors = [f"{list(e.absolute_path)}: {e.message}" for e in validator.iter_errors(data)]
    assert errors == []


#: Files of every form the loader accepts (each checked to load here).
ACCEPTED = [
    "system: {mass: 1, damping: 0.1, stiffness: 4}\nsimulation: {duration: 1, step: 0.01}",
    "system: {natural_frequency: 2}\nforcing: {amplitude: 1}\n"
    "sweep: {frequency_hz: {start: 0.1, stop: 1, points: 50, spacing: log}, reference_hz: 0.3}",
    "system: {mass: [[1, 0], [0, 2]], stiffness: [[3, -1], [-1, 1]], "
    "damping: {rayleigh: {alpha: 0.1}}}\nsimulation: {duration: 1, step: 0.01, "
    "integrator: dop853, rtol: 1e-6}\ninitial: [{displacement: [1, 0]}, {velocity: [0, 1]}]",
    "system: {mass: [[1, 0], [0, 1]], stiffness: [[2, -1], [-1, 2]], damping: {modal: 0.02}}\n"
    "forcing: [{type: step, amplitude: [1, 0]}, {type: harmonic, amplitude: [0, 1], "
    "frequency_ratio: 0.5, phase: 30}]\nsimulation: {duration: 2, step: 0.01, integrator: exact}",
    "system: {chain: {masses: [1, 1, 1], springs: [1, 1, 1, 1], dampers: [0, 0, 0, 0.1]}}\n"
    "forcing: {type: pulse, shape: half-sine, amplitude: [1, 0, 0], duration: 0.5}\n"
    "simulation: {duration: 5, step: 0.01}",
    "system: {mass: 1, stiffness: 4}\nforcing: {type: chirp, amplitude: 1, start_frequency_hz:"
    " 0.1, stop_frequency: 5, sweep_duration: 10, spacing: log}\n"
    "simulation: {duration: 10, step: 0.01}",
    "system: {mass: 1, stiffness: 4}\nforcing: {type: table, time: [0, 1, 2], values: [0, 1, 0]}"
    "\nsimulation: {duration: 2, step: 0.01}",
    "system: {mass: 1, stiffness: 4}\nforcing: {type: unbalance, mass_eccentricity: 0.01, "
    "frequency_hz: 1, dof: 1}\nsimulation: {duration: 2, step: 0.01}",
    "system: {mass: 1, stiffness: 4}\nforcing: [{type: impulse, magnitude: 1, at: 0.5}, "
    "{type: ramp, amplitude: 1, rise_time: 1}]\nsimulation: {duration: 2, step: 0.01}",
    "system: {mass: 1, stiffness: 4, damping: 0.1}\nbase: {acceleration: {type: table, "
    "time: [0, 1, 2], values: [0, 1, 0]}}\nsimulation: {duration: 2, step: 0.01}\n"
    "spectrum: {periods: {start: 0.1, stop: 2, points: 10}, damping_ratios: [0, 0.05]}",
    "system: {mass: 1, stiffness: 4}\nbase: {displacement: {type: harmonic, amplitude: 0.01}}\n"
    "sweep: {ratio: {start: 0, stop: 3, points: 30}}",
    "name: family.a\ntitle: null\nsystem: {natural_frequency: 1, damping_ratio: 0.1}\n"
    "forcing: {amplitude: 1, frequency_ratio: 0.9}\nsimulation: {duration: 5, step: 0.1}\n"
    "study: {vary: {system.damping_ratio: {start: 0.1, stop: 0.5, points: 3}, "
    "forcing.frequency_ratio: [0.5, 1]}}",
]


@pytest.mark.parametrize("text", ACCEPTED)
def test_what_the_loader_accepts_passes_the_schema(text, validator):
    data, _ = parse(text, "<test>")
    scenario_from_data(data)  # accepted by the loader
    errors = [f"{list(e.absolute_path)}: {e.message}" for e in validator.iter_errors(data)]
    assert errors == []


#: Files the loader refuses for the kind of a value or a key, and the schema refuses too.
REFUSED = [
    "system: {mass: 1kg, stiffness: 4}\nsimulation: {duration: 1, step: 0.01}",
    "system: {mass: true, stiffness: 4}\nsimulation: {duration: 1, step: 0.01}",
    "system: {mass: -1, stiffness: 4}\nsimulation: {duration: 1, step: 0.01}",
    "system: {mass: 1, stiffness: 4, spring: 2}\nsimulation: {duration: 1, step: 0.01}",
    "system: {mass: 1, stiffness: 4}\nsimulation: {duration: 1, step: 0.01, integrator: rk5}",
    "system: {mass: 1, stiffness: 4}\nforcing: {type: sine, amplitude: 1}\n"
    "simulation: {duration: 1, step: 0.01}",
    "system: {mass: 1, stiffness: 4}\nforcing: {amplitude: [1, x], frequency: 1}\n"
    "simulation: {duration: 1, step: 0.01}",
    "name: a/b\nsystem: {mass: 1, stiffness: 4}\nsimulation: {duration: 1, step: 0.01}",
    "system: {mass: 1, stiffness: 4}\nforcing: {amplitude: 1}\n"
    "sweep: {ratio: {start: 0, stop: 3, points: 2}}",
    "system: {mass: 1, stiffness: 4}\nsimulation: {duration: 1, step: 0.01}\n"
    "study: {vary: {name: [1, 2]}}",
    "system: {mass: 1, stiffness: 4}\nsimulation: {duration: 1e200, step: 0.01}",
]


@pytest.mark.parametrize("text", REFUSED)
def test_what_the_loader_refuses_for_its_kind_the_schema_refuses(text, validator):
    data, _ = parse(text, "<test>")
    with pytest.raises(ConfigError):
        scenario_from_data(data)
    assert not validator.is_valid(data)

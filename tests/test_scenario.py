"""Scenario loading: every shipped config, the contract's keys, and precise error messages."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from springmass.errors import ConfigError
from springmass.scenario import load_scenario, scenario_from_data

CONFIGS = sorted((Path(__file__).parent.parent / "configs").glob("*.yaml"))

SIM = {"duration": 10.0, "step": 0.01}


def build(**sections):
    data = {"system": {"mass": 1.0, "stiffness": 1.0}, "simulation": dict(SIM)}
    data.update(sections)
    return scenario_from_data(data, "test.yaml")


def problems(**sections) -> str:
    with pytest.raises(ConfigError) as info:
        build(**sections)
    return str(info.value)


@pytest.mark.parametrize("stem", ["my scenario", "x.", "r\u00e9sum\u00e9"])
def test_a_file_name_that_cannot_be_a_name_says_so(tmp_path, stem):
    """Regression: the error blamed a ``name:`` key (at line 1) that the file does not have."""
    path = tmp_path / f"{stem}.yaml"
    path.write_text("system: {mass: 1, stiffness: 4}\nsimulation: {duration: 1, step: 0.1}\n")
    with pytest.raises(ConfigError) as info:
        load_scenario(path)
    (problem,) = info.value.problems
    assert problem.path == () and problem.line is None
    assert f"the file name {stem!r} cannot be the scenario's name" in problem.message
    assert "add a `name:` or rename the file" in problem.message
    named = tmp_path / f"{stem}-named.yaml"
    named.write_text("name: fine\n" + path.read_text())
    assert load_scenario(named).name == "fine"


def test_name_defaults_to_file_stem(tmp_path):
    path = tmp_path / "my-case.yaml"
    path.write_text("system: {mass: 1, stiffness: 4}\nsimulation: {duration: 1, step: 0.1}\n")
    assert load_scenario(path).name == "my-case"


def test_natural_frequency_form():
    s = build(system={"natural_frequency": 2.0, "damping_ratio": 0.1, "mass": 3.0})
    system = s.system_model()
    # k = m w^2 = 12, c = 2 zeta sqrt(k m) = 2 * 0.1 * 6 = 1.2
    np.testing.assert_allclose([system.K[0, 0], system.C[0, 0]], [12.0, 1.2], rtol=1e-15)


def test_frequency_ratio_uses_natural_frequency():
    s = build(
        system={"mass": 4.0, "stiffness": 16.0},
        forcing={"amplitude": 1.0, "frequency_ratio": 0.9, "phase": 90},
    )
    force = s.force_model(s.system_model())
    assert force.omega == pytest.approx(0.9 * 2.0, rel=1e-15)
    assert force.phase == pytest.approx(math.pi / 2, rel=1e-15)


def test_several_initial_states():
    s = build(initial=[{"displacement": 1.0}, {"velocity": -2.0}])
    x0, v0 = s.initial_arrays(s.system_model())
    np.testing.assert_array_equal(x0, [[1.0], [0.0]])
    np.testing.assert_array_equal(v0, [[0.0], [-2.0]])


def test_matrix_and_chain_forms_agree():
    chain = build(
        system={"chain": {"masses": [2, 3], "springs": [1, 1], "dampers": [0.002, 0.001]}}
    )
    matrices = build(
        system={
            "mass": [[2, 0], [0, 3]],
            "stiffness": [[2, -1], [-1, 1]],
            "damping": [[0.003, -0.001], [-0.001, 0.001]],
        }
    )
    a, b = chain.system_model(), matrices.system_model()
    np.testing.assert_allclose(a.K, b.K)
    np.testing.assert_allclose(a.C, b.C, atol=1e-18)


def test_rayleigh_and_modal_damping():
    base = {"mass": [[2, 0], [0, 3]], "stiffness": [[2, -1], [-1, 1]]}
    s = build(system={**base, "damping": {"rayleigh": {"alpha": 0.1, "beta": 0.01}}})
    np.testing.assert_allclose(
        s.system_model().C, 0.1 * np.diag([2, 3]) + 0.01 * np.array([[2, -1], [-1, 1]]), rtol=1e-15
    )
    s = build(system={**base, "damping": {"modal": 0.02}})
    from springmass.modal import modal_analysis

    np.testing.assert_allclose(
        modal_analysis(s.system_model()).damping_ratios, [0.02, 0.02], rtol=1e-12
    )


@pytest.mark.parametrize(
    ("sections", "fragment"),
    [
        ({"system": {"mass": -1, "stiffness": 1}}, "[system -> mass] must be > 0 (got -1.0)"),
        ({"system": {"mass": 1, "stiffnes": 1}}, "did you mean 'stiffness'?"),
        ({"system": {"mass": "1", "stiffness": 1}}, "must be a number, not the string '1'"),
        ({"system": {"mass": True, "stiffness": 1}}, "not the boolean true"),
        ({"system": {"mass": 1, "stiffness": float("inf")}}, "must be a finite number"),
        ({"system": {"mass": 1, "stiffness": 1, "natural_frequency": 1}}, "not both"),
        ({"system": {"mass": 1, "damping": -0.1, "stiffness": 1}}, "must be >= 0"),
        ({"forcing": {"amplitude": 1, "frequency": 1, "frequency_ratio": 1}}, "both given"),
        ({"forcing": {"amplitude": 1}}, "neither given"),
        ({"simulation": {"duration": 1, "step": 0.1, "integrator": "rk5"}}, "did you mean 'rk45'"),
        ({"simulation": {"duration": 1, "step": 2}}, "[simulation -> step] (2 s) must not exceed"),
        ({"simulation": {"duration": 1, "step": 0}}, "[simulation -> step] must be > 0"),
        ({"simulation": {"step": 0.1}}, "[simulation -> duration] is required"),
        ({"name": "../escape"}, "[name] must be letters"),
        ({"name": "a/b"}, "[name] must be letters"),
        ({"system": [1, 2]}, "[system] must be a mapping"),
        (
            {"system": {"mass": [[1, 0], [0, 1]], "stiffness": [[1, 2], [0, 1]]}},
            "[system -> stiffness] must be symmetric",
        ),
        (
            {"system": {"mass": [[1, 0], [0, 1]], "stiffness": [[1, 0], [0, 1, 2]]}},
            "[system -> stiffness] must be square",
        ),
        (
            {"system": {"chain": {"masses": [1, 1], "springs": [1]}}},
            "[system -> chain -> springs] needs 2 entries",
        ),
        (
            {
                "system": {"mass": 1, "stiffness": 0},
                "forcing": {"amplitude": 1, "frequency_ratio": 1},
            },
            "a free mass",
        ),
        ({"initial": {"displacement": [1, 2]}}, "[initial -> displacement] must have 1 entries"),
        ({"initial": []}, "[initial] must hold at least one state"),
        ({"simulation": None}, "needs a `simulation:` section, a `sweep:` section, or both"),
    ],
)
def test_bad_input_messages(sections, fragment):
    assert fragment in problems(**sections)


def test_all_problems_reported_at_once():
    text = problems(system={"mass": -1, "stiffness": -1}, simulation={"duration": -1, "step": 1})
    assert "[system -> mass]" in text and "[system -> stiffness]" in text
    assert "[simulation -> duration]" in text


def test_error_names_file_and_line(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("system:\n  mass: 1\n  stiffness: -3\nsimulation: {duration: 1, step: 0.1}\n")
    with pytest.raises(ConfigError) as info:
        load_scenario(path)
    assert f"{path}:3: [system -> stiffness] must be >= 0" in str(info.value)


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("system: [1, 2\n", "case.yaml:1: is not valid YAML: the `[` at column 9 is not closed"),
        ("", "is empty"),
        ("- 1\n- 2\n", "must be a mapping of sections"),
        ("42\n", "must be a mapping of sections"),
        ("system: !!python/object/apply:os.system ['echo hacked']\n", "is not valid YAML"),
        ("system: {mass: 1, mass: 2}\n", "[system -> mass] appears twice"),
        # regression: the reader's error escaped parse() as a traceback
        (
            'title: "a\x07b"\nsystem: {mass: 1}\n',
            "special characters are not allowed (character U+0007 at line 1)",
        ),
        (
            "a: &a [1, 2]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
            "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\n"
            "d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]\n"
            "e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]\n"
            "f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]\n"
            "g: [*f, *f, *f, *f, *f, *f, *f, *f, *f]\n",
            "expands to more than",
        ),
    ],
)
def test_bad_files(tmp_path, text, fragment):
    path = tmp_path / "case.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as info:
        load_scenario(path)
    assert fragment in str(info.value)


def test_non_utf8_missing_and_directory(tmp_path):
    bad = tmp_path / "latin.yaml"
    bad.write_bytes(b"title: caf\xe9\n")
    with pytest.raises(ConfigError, match="is not UTF-8 text"):
        load_scenario(bad)
    with pytest.raises(ConfigError, match="no such file"):
        load_scenario(tmp_path / "missing.yaml")
    with pytest.raises(ConfigError, match="is a folder, not a file"):
        load_scenario(tmp_path)


def test_user_text_is_echoed_escaped():
    # regression: names and integrator names were echoed raw, so a control character from a
    # double-quoted YAML escape reached the terminal
    text = problems(
        name="a\x1b[2Jb", simulation={"duration": 1, "step": 0.1, "integrator": "rk\x074"}
    )
    assert "\x1b" not in text and "\x07" not in text
    assert "'a\\x1b[2Jb'" in text and "'rk\\x074'" in text


def test_output_times_limit_is_the_engines():
    """The scenario check counts output times as the engine does: MAX_POINTS and no more."""
    from springmass.simulation import MAX_POINTS

    def data(duration):
        return {
            "system": {"mass": 1.0, "stiffness": 1.0},
            "simulation": {"duration": duration, "step": 1.0},
        }

    scenario_from_data(data(MAX_POINTS - 1.0), "ok.yaml")
    with pytest.raises(ConfigError, match="over the limit"):
        scenario_from_data(data(float(MAX_POINTS)), "over.yaml")


def test_every_problem_of_a_system_and_its_sizes_at_once(tmp_path):
    """Regression: five problems took four rounds of validate: the first problem of the
    system (and then of its matrices) stopped every other check."""
    path = tmp_path / "phys.yaml"
    path.write_text(
        "system:\n  mass: [[1, 0], [0, -1]]\n  stiffness: [[2, -1], [-1.5, 1]]\n"
        "  damping: {modal: [0.1, 0.2, 0.3]}\n"
        "forcing: {amplitude: [1, 2, 3], frequency_ratio: 1}\n"
        "initial: {displacement: [1]}\nsimulation: {duration: 10, step: 0.1}\n"
    )
    with pytest.raises(ConfigError) as info:
        load_scenario(path)
    found = {(p.path, p.message.split(";")[0]) for p in info.value.problems}
    assert found == {
        (("system", "mass"), "must be positive definite"),
        (("system", "stiffness"), "must be symmetric"),
        (("system", "damping", "modal"), "must be one ratio or 2 (one per mode)"),
        (("initial", "displacement"), "must have 2 entries, one per degree of freedom"),
        (("forcing", "amplitude"), "must have 2 entries, one per degree of freedom"),
    }


def test_a_study_problem_is_filed_under_the_field_at_fault():
    data = {
        "system": {"mass": 1, "stiffness": 1},
        "forcing": {"amplitude": 1, "frequency": 0.5},
        "simulation": {"duration": 10, "step": 0.1},
        "study": {"vary": {"simulation.step": [0.1, 0.2], "system.mass": [1, -2]}},
    }
    with pytest.raises(ConfigError) as info:
        scenario_from_data(data, "study.yaml")
    (problem,) = info.value.problems
    assert problem.path == ("study", "vary", "system.mass")
    assert "[system -> mass]" in problem.message


def load_text(tmp_path, text: str):
    path = tmp_path / "case.yaml"
    path.write_text(text)
    return load_scenario(path)


def test_leading_zero_is_decimal(tmp_path):
    # was: YAML 1.1 octal, stiffness 8 N/m
    scenario = load_text(
        tmp_path, "system: {mass: 1, stiffness: 010}\nsimulation: {duration: 1, step: 0.1}\n"
    )
    assert scenario.system_model().K[0, 0] == 10.0


@pytest.mark.parametrize("literal", ["1:30", "1_000", "0x10", "0o17", "0b101", "yes", "on"])
def test_yaml_1_1_numbers_and_booleans_are_not_numbers(tmp_path, literal):
    # was: 90, 1000, 16, (0o17 was text), 5, true, true
    with pytest.raises(ConfigError) as info:
        load_text(
            tmp_path,
            f"system:\n  mass: 1\n  stiffness: {literal}\nsimulation: {{duration: 1, step: 0.1}}\n",
        )
    (problem,) = info.value.problems
    assert (problem.path, problem.line) == (("system", "stiffness"), 3)
    assert problem.message.startswith(f"must be a number, not the string {literal!r}")


@pytest.mark.parametrize(
    ("section", "literal", "hint"),
    [
        # was: "(write numbers without quotes)" for every one of these
        (
            "simulation: {duration: %s, step: 0.01}",
            "150 s",
            "units are not written: write 150, in seconds",
        ),
        (
            "simulation: {duration: %s, step: 0.01}",
            "150s",
            "units are not written: write 150, in seconds",
        ),
        (
            "simulation: {duration: %s, step: 0.01}",
            "150 ms",
            "units are not written: write the number alone, in seconds",
        ),
        ("system: {mass: 1, stiffness: %s}", "4 N/m", "units are not written: write 4, in N/m"),
        ("system: {mass: %s, stiffness: 4}", "2 kg", "units are not written: write 2, in kg"),
        (
            "system: {natural_frequency: %s}",
            "10 Hz",
            "units are not written: write the number alone, in rad/s",
        ),
        ("system: {natural_frequency: 1, damping_ratio: %s}", "5%", "write 0.05"),
        ("system: {natural_frequency: 1, damping_ratio: %s}", "12.5 %", "write 0.125"),
        ("system: {mass: 1, stiffness: %s}", '"1,5"', "decimal point, not comma: 1.5"),
        (
            "system: {mass: 1, stiffness: %s}",
            '"1,000"',
            "no separators in numbers: write 1000, or 1.000",
        ),
        ("system: {mass: 1, stiffness: %s}", "1_000", "no separators in numbers: write 1000"),
        ("system: {mass: 1, stiffness: %s}", "one", "write it in digits: 1"),
        ("system: {mass: 1, stiffness: %s}", '"150"', "write numbers without quotes"),
        ("system: {mass: 1, stiffness: %s}", "'2.5e3'", "write numbers without quotes"),
        (
            "simulation: {duration: %s, step: 0.01}",
            "1:30",
            "write one number: 90 for 1:30 as minutes:seconds",
        ),
        ("system: {mass: 1, stiffness: %s}", "0x10", "write numbers in decimal: 16"),
        ("system: {mass: 1, stiffness: %s}", "0o17", "write numbers in decimal: 15"),
        ("system: {mass: 1, stiffness: %s}", "0b101", "write numbers in decimal: 5"),
        (
            "system: {mass: 1, stiffness: %s}",
            "2*2",
            "expressions are not evaluated: write the value",
        ),
        (
            "forcing: {amplitude: [%s], frequency: 1}",
            "3 N",
            "units are not written: write 3, in N",
        ),
    ],
)
def test_a_number_written_as_text_gets_the_hint_that_fits(tmp_path, section, literal, hint):
    sections = {
        "system": "system: {mass: 1, stiffness: 4}",
        "simulation": "simulation: {duration: 1, step: 0.01}",
        "forcing": "forcing: {amplitude: 1, frequency: 1}",
    }
    sections[section.split(":")[0]] = section % literal
    with pytest.raises(ConfigError) as info:
        load_text(tmp_path, "\n".join(sections.values()) + "\n")
    (problem,) = info.value.problems
    assert problem.message.endswith(f" ({hint})"), problem.message
    assert problem.line == 1 + [literal in line for line in sections.values()].index(True)


@pytest.mark.parametrize("literal", ["abc", "yes", "1.2.3"])
def test_text_that_is_no_number_gets_no_hint(tmp_path, literal):
    with pytest.raises(
        ConfigError,
        match=rf"case\.yaml:1: \[system -> stiffness\] must be a number, not the string "
        rf"'{re.escape(literal)}'$",
    ):
        load_text(
            tmp_path,
            f"system: {{mass: 1, stiffness: {literal}}}\nsimulation: {{duration: 1, step: 0.1}}\n",
        )


@pytest.mark.parametrize(
    ("section", "key", "meant"),
    [
        # was: "remove it (allowed here: ...)": difflib finds nothing close to a symbol
        ({"system": {"natural_frequency": 1.0, "zeta": 0.1}}, "zeta", "damping_ratio"),
        ({"system": {"mass": 1.0, "k": 4.0}}, "k", "stiffness"),
        ({"system": {"m": 1.0, "stiffness": 4.0}}, "m", "mass"),
        ({"system": {"mass": 1.0, "stiffness": 4.0, "c": 0.1}}, "c", "damping"),
        ({"system": {"wn": 2.0}}, "wn", "natural_frequency"),
        ({"system": {"omega_n": 2.0}}, "omega_n", "natural_frequency"),
        ({"system": {"chain": {"masses": [1], "springs": [1], "c": [0.1]}}}, "c", "dampers"),
        ({"forcing": {"amplitude": 1.0, "omega": 2.0}}, "omega", "frequency"),
        ({"simulation": {"duration": 1.0, "step": 0.1, "method": "rk4"}}, "method", "integrator"),
    ],
)
def test_common_synonyms_get_a_did_you_mean(section, key, meant):
    data = {"system": {"mass": 1.0, "stiffness": 4.0}, "simulation": dict(SIM), **section}
    with pytest.raises(ConfigError) as info:
        scenario_from_data(data, "test.yaml")
    messages = {p.path[-1]: p.message for p in info.value.problems}
    assert messages[key] == f"unknown key {key!r}; did you mean {meant!r}?"


LONG = 100_000  # characters of one value


@pytest.mark.parametrize(
    ("text", "echo"),
    [
        # was: the whole value in the message (a 1 MB file gave a 1 MB line)
        ("x" * LONG + "\n", "not the string '" + "x" * 57 + f"...' ({LONG:,} characters)"),
        (
            'system: {mass: 1, stiffness: "' + "9" * LONG + '"}\n',
            "not the string '" + "9" * 57 + f"...' ({LONG:,} characters)",
        ),
        (
            "system: {mass: 1, stiffness: 1}\n? " + "k" * LONG + "\n: 1\n",
            "[" + "k" * 57 + f"... ({LONG:,} characters)] unknown key '" + "k" * 57 + "...'",
        ),
        (
            "system: {mass: 1, stiffness: 1}\nsimulation: {duration: 1, step: 0.1, integrator: "
            + "r" * LONG
            + "}\n",
            "unknown integrator '" + "r" * 57 + f"...' ({LONG:,} characters); choose one of",
        ),
        (
            'name: "' + "a/" * (LONG // 2) + '"\nsystem: {mass: 1, stiffness: 1}\n',
            "got '" + "a/" * 28 + f"a...' ({LONG:,} characters)",
        ),
    ],
)
def test_a_long_value_is_echoed_cut_to_60_characters(tmp_path, text, echo):
    if "simulation" not in text and text.startswith(("system", "name")):
        text += "simulation: {duration: 1, step: 0.1}\n"
    with pytest.raises(ConfigError) as info:
        load_text(tmp_path, text)
    lines = str(info.value).splitlines()
    assert any(echo in line for line in lines), lines
    assert max(map(len, lines)) < 400


def test_a_short_value_is_echoed_whole():
    assert "must be a number, not the string '" + "x" * 60 + "'" in problems(
        system={"mass": "x" * 60, "stiffness": 1}
    )


@pytest.mark.parametrize(
    ("section", "message"),
    [
        # was: no hint for a whole number written as text
        (
            {"simulation": {**SIM, "max_evaluations": "1_000_000"}},
            "[simulation -> max_evaluations] must be a whole number, not the string '1_000_000' "
            "(no separators in numbers: write 1000000)",
        ),
        (
            {
                "forcing": {"amplitude": 1},
                "sweep": {"ratio": {"start": 0, "stop": 2, "points": "50"}},
            },
            "[sweep -> ratio -> points] must be a whole number, not the string '50' "
            "(write numbers without quotes)",
        ),
    ],
)
def test_a_whole_number_written_as_text_gets_a_hint(section, message):
    assert message in problems(**section)


# --- a sweep grid must be strictly increasing in doubles (Issue 9, item 3: the reviewer's F4)
#
# Before: `validate` said ok and `sweep` ended "internal error (ValueError: `omega` must be
# strictly increasing)". References: linspace(1, 1 + 5 ulp, n) holds n distinct doubles
# exactly for n <= 6 (steps of a whole number of ulps, or rounding to them), never for 7
# (steps of 5/6 ulp collide); no grid of 3 fits between two adjacent doubles.

TWO_DOF = {"mass": [[1, 0], [0, 1]], "stiffness": [[2, -1], [-1, 2]]}
ONE_PLUS_5_ULP = 1.0 + 5 * 2.0**-52  # 1.000000000000001 as read


def sweep_scenario(sweep: dict):
    return scenario_from_data(
        {"system": TWO_DOF, "forcing": {"amplitude": [1, 0]}, "sweep": sweep}, "test.yaml"
    )


@pytest.mark.parametrize(
    ("sweep", "message"),
    [
        (
            {"frequency": {"start": 1, "stop": 1.0000000000000002, "points": 3}},
            "[sweep -> frequency -> points] start (1.0) and stop (1.0000000000000002) are too "
            "close for any grid of 3 or more distinct values; widen the range",
        ),
        (
            {"ratio": {"start": 0.5, "stop": 0.5000000000000001, "points": 3}},
            "[sweep -> ratio -> points] start (0.5) and stop (0.5000000000000001) are too "
            "close for any grid of 3 or more distinct values; widen the range",
        ),
        (
            {"frequency": {"start": 1, "stop": 1.000000000000001, "points": 100}},
            "[sweep -> frequency -> points] start (1.0) and stop (1.000000000000001) are too "
            "close for 100 distinct values in double precision; use at most 6 points, or "
            "widen the range",
        ),
        (
            {"frequency": {"start": 1, "stop": 1.000000000000001, "points": 7, "spacing": "log"}},
            "[sweep -> frequency -> points] start (1.0) and stop (1.000000000000001) are too "
            "close for 7 distinct values in double precision; use at most",
        ),
        (  # distinct ratios whose products with the reference round together: spacing
            # eps below 2, 2 eps above 2 = 1.0000001 x 1.99...
            {
                "reference": 1.0000001,
                "ratio": {"start": 1.9999999999999993, "stop": 1.9999999999999998, "points": 3},
            },
            "[sweep -> ratio -> points] with reference 1.0000001 rad/s (omega = ratio x "
            "reference), start (1.9999999999999993) and stop (1.9999999999999998) are too "
            "close for any grid of 3 or more distinct values; widen the range",
        ),
    ],
)
def test_a_sweep_grid_of_values_no_double_separates_is_refused(sweep, message):
    with pytest.raises(ConfigError) as info:
        sweep_scenario(sweep)
    (problem,) = info.value.problems
    assert message in str(info.value)
    assert "\n" not in problem.message


@pytest.mark.parametrize("spacing", ["linear", "log"])
def test_the_most_points_a_crowded_sweep_is_told_to_use_do_fit(spacing):
    """The number the message gives is a grid that loads and sweeps; one more is refused."""
    from springmass.app.sweep import sweep

    crowded = {"start": 1, "stop": ONE_PLUS_5_ULP, "points": 50, "spacing": spacing}
    with pytest.raises(ConfigError, match=r"use at most (\d+) points") as info:
        sweep_scenario({"frequency": crowded})
    most = int(re.search(r"use at most (\d+) points", str(info.value)).group(1))
    assert most == 6 if spacing == "linear" else 3 <= most <= 6
    fits = sweep_scenario({"frequency": {**crowded, "points": most}})
    omega, _ = fits.sweep_grid(fits.system_model())
    assert omega.size == most and np.all(np.diff(omega) > 0)
    assert omega[0] == 1.0 and omega[-1] == ONE_PLUS_5_ULP
    assert sweep(fits).omega.size == most
    with pytest.raises(ConfigError, match=rf"too close for {most + 1} distinct values"):
        sweep_scenario({"frequency": {**crowded, "points": most + 1}})


def test_a_points_override_is_held_to_the_same_rule():
    """`sweep --points N` goes through sweep_grid(points=N): refused there, not in the core."""
    scenario = sweep_scenario({"frequency": {"start": 1, "stop": ONE_PLUS_5_ULP, "points": 5}})
    system = scenario.system_model()
    with pytest.raises(ConfigError) as info:
        scenario.sweep_grid(system, points=50)
    assert str(info.value).endswith(
        "[sweep -> frequency -> points] overridden to 50 points, start (1.0) and stop "
        "(1.000000000000001) are too close for 50 distinct values in double precision; use "
        "at most 6 points, or widen the range"
    )
    omega, _ = scenario.sweep_grid(system, points=6)
    np.testing.assert_array_equal(omega, 1.0 + np.arange(6) * 2.0**-52)


def test_a_ratio_grid_is_checked_against_the_computed_reference():
    """Without `reference:`, the omega grid is ratio x the lowest natural frequency (1 rad/s
    here, exact: eigenvalues 1 and 3 of K): distinct ratios, distinct omegas."""
    scenario = sweep_scenario({"ratio": {"start": 0.5, "stop": 2.0, "points": 4}})
    omega, reference = scenario.sweep_grid(scenario.system_model())
    assert reference == pytest.approx(1.0, rel=1e-15)
    np.testing.assert_array_equal(omega, np.linspace(0.5, 2.0, 4) * reference)


# ---------------------------------------------------------------- hints that fit


def refusal_of(tmp_path, text: str):
    """The one problem of loading ``text`` as a file."""
    path = tmp_path / "case.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as info:
        load_scenario(path)
    (problem,) = info.value.problems
    return problem


VALID_TEXT = "system: {mass: 1.0, stiffness: 4.0}\nsimulation: {duration: 1.0, step: 0.01}\n"


@pytest.mark.parametrize(
    ("text", "path", "line", "message"),
    [
        # was: "must be a whole number, not 5.0" with no hint (max_evaluations: 1e3 had one)
        (
            "system: {mass: 1.0, stiffness: 4.0}\nforcing: {amplitude: 1.0}\n"
            "sweep: {ratio: {start: 0.1, stop: 3.0, points: 5.0}}\n",
            ("sweep", "ratio", "points"),
            3,
            "must be a whole number, not 5.0 (write 5)",
        ),
        # was: "must be text, not 10", no hint that quotes keep 010 as text
        (
            "name: 010\n" + VALID_TEXT,
            ("name",),
            1,
            'must be text, not 10 (write name: "010" to keep it as text)',
        ),
        (
            VALID_TEXT + "title: 1.50\n",
            ("title",),
            3,
            'must be text, not 1.5 (write title: "1.50" to keep it as text)',
        ),
        # was: "... single inner dots only (it names the output folder); got None"
        (
            "name: ~\n" + VALID_TEXT,
            ("name",),
            1,
            "is empty (null); write a name, or remove the line to use the file's name",
        ),
        # was: "did you mean 'damping_ratio'?", a word that only shares a suffix
        (
            "system: {mass: 1.0, stiffness: 4.0, mass_ratio: 2}\n"
            "simulation: {duration: 1.0, step: 0.01}\n",
            ("system", "mass_ratio"),
            1,
            "unknown key 'mass_ratio'; remove it (allowed here: damping, damping_ratio, mass, "
            "natural_frequency, stiffness)",
        ),
        # was: reported on line 2, the key's, not the bad entry's
        (
            "system:\n  mass: [[1, 0],\n         [0, x]]\n  stiffness: [[2, -1], [-1, 2]]\n"
            "simulation: {duration: 1.0, step: 0.01}\n",
            ("system", "mass"),
            3,
            "must be a number or a matrix of numbers; found the string 'x' in it",
        ),
        (
            "system:\n  mass: 1.0\n  stiffness: 1.0\ninitial:\n  displacement:\n    - 1\n"
            "    - 1 m\nsimulation: {duration: 1.0, step: 0.01}\n",
            ("initial", "displacement"),
            7,
            "must be a number or a list of numbers; found the string '1 m' in it (units are not "
            "written: write 1, in m)",
        ),
    ],
)
def test_refusals_carry_the_hint_that_fits_on_the_right_line(tmp_path, text, path, line, message):
    problem = refusal_of(tmp_path, text)
    assert (problem.path, problem.line, problem.message) == (path, line, message)


def test_a_sweep_may_be_given_in_hz():
    """frequency_hz and reference_hz are the rad/s sweep times 2 pi: the same grid, the same
    response (issue 11: every frequency may be given in Hz)."""
    import springmass

    base = {
        "system": {"mass": 1.0, "stiffness": 400.0, "damping": 2.0},
        "forcing": {"amplitude": 1.0},
    }
    rad = scenario_from_data(
        {
            **base,
            "sweep": {"frequency": {"start": 2 * math.pi, "stop": 20 * math.pi, "points": 50}},
        },
        default_name="rad",
    )
    hz = scenario_from_data(
        {**base, "sweep": {"frequency_hz": {"start": 1.0, "stop": 10.0, "points": 50}}},
        default_name="hz",
    )
    a, b = springmass.sweep(rad), springmass.sweep(hz)
    np.testing.assert_allclose(b.omega, a.omega, rtol=1e-15)
    np.testing.assert_allclose(b.response, a.response, rtol=1e-12)
    ratio = scenario_from_data(
        {**base, "sweep": {"reference_hz": 2.0, "ratio": {"start": 0.5, "stop": 2, "points": 5}}},
        default_name="ratio",
    )
    assert springmass.sweep(ratio).reference == 4 * math.pi
    with pytest.raises(ConfigError, match=r"\[sweep -> reference_hz\] give reference .* not both"):
        scenario_from_data(
            {
                **base,
                "sweep": {
                    "reference": 1.0,
                    "reference_hz": 2.0,
                    "ratio": {"start": 0.5, "stop": 2},
                },
            },
            default_name="both",
        )

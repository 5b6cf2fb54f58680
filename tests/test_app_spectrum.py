"""``springmass spectrum`` (springmass.app.spectrum) and the shipped earthquake scenario."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from cli_runner import invoke

from springmass.app.run import run_all
from springmass.app.spectrum import spectrum
from springmass.errors import ConfigError
from springmass.records import synthetic_ground_motion
from springmass.scenario import load_scenario, scenario_from_data
from springmass.scenario.tables import read_table
from springmass.spectrum import response_spectrum

ROOT = Path(__file__).parent.parent
BUILDING = ROOT / "configs" / "shear-building-earthquake.yaml"
RECORD = ROOT / "configs" / "records" / "synthetic-ground-motion.csv"


def read_csv(path) -> dict[str, np.ndarray]:
    header = path.read_text().splitlines()[0].split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return dict(zip(header, data.T))


def test_the_committed_record_is_the_generator_s_bit_for_bit():
    t, a = synthetic_ground_motion()
    time, values = read_table(RECORD.name, str(RECORD), ("record",))
    np.testing.assert_array_equal(time, t)
    np.testing.assert_array_equal(values[:, 0], a)


@pytest.fixture(scope="module")
def building(tmp_path_factory):
    out = tmp_path_factory.mktemp("out")
    scenario = load_scenario(BUILDING)
    paths, warnings = run_all(scenario, out)
    return scenario, out / scenario.name, paths, warnings


def test_the_building_runs_with_no_warning_and_writes_its_spectrum(building):
    _, folder, paths, warnings = building
    assert warnings == []
    names = {p.name for p in paths}
    assert {"timeseries.csv", "spectrum.csv", "spectrum.png", "summary.json"} <= names
    header = (folder / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert header[-3:] == ["a1_abs", "a2_abs", "a3_abs"]
    document = json.loads((folder / "summary.json").read_text())
    assert document["base"]["file"] == "records/synthetic-ground-motion.csv"
    assert document["spectrum"]["damping_ratios"] == [0.02, 0.05]


def test_the_building_s_spectrum_at_one_period_is_a_direct_call(building):
    scenario, folder, _, _ = building
    t, a = synthetic_ground_motion()
    table = read_csv(folder / "spectrum.csv")
    periods = scenario.spectrum.periods.grid()
    i = 57  # any period of the grid: the row of zeta = 0.05 there
    row = np.flatnonzero((table["damping_ratio"] == 0.05) & (table["period"] == periods[i]))
    assert row.size == 1
    direct = response_spectrum(t, a, [periods[i]], [0.05])
    for key in ("sd", "sv", "sa", "psv", "psa"):
        assert table[key][row[0]] == pytest.approx(float(getattr(direct, key)[0, 0]), rel=1e-15)
    document = json.loads((folder / "summary.json").read_text())
    whole = response_spectrum(t, a, periods, [0.02, 0.05])
    assert document["spectrum"]["peak_psa"] == whole.peak_psa.tolist()
    assert document["spectrum"]["peak_psa_period"] == whole.peak_psa_period.tolist()


def test_interstorey_drifts_are_differences_of_relative_columns(building):
    """The run is relative to the ground: the exact first-storey drift x1 beside the
    newmark one, and a floor's absolute acceleration of the order of the record's PGA."""
    _, folder, _, _ = building
    c = read_csv(folder / "timeseries.csv")
    drift = np.column_stack([c["x1"], c["x2"] - c["x1"], c["x3"] - c["x2"]])
    exact = np.column_stack(
        [c["x1_exact"], c["x2_exact"] - c["x1_exact"], c["x3_exact"] - c["x2_exact"]]
    )
    assert np.max(np.abs(drift - exact)) < 0.02 * np.max(np.abs(exact))
    assert 1.0 < np.max(np.abs(c["a3_abs"])) < 30.0  # PGA 3 m/s^2, amplified by the building


def test_the_spectrum_command_writes_the_spectrum_alone(tmp_path):
    result = invoke("spectrum", str(BUILDING), "--out", str(tmp_path), "--jobs", "1")
    assert result.exit_code == 0, result.output
    folder = tmp_path / "shear-building-earthquake"
    assert sorted(p.name for p in folder.iterdir()) == [
        "mode_shapes.png",
        "modes.csv",
        "spectrum.csv",
        "spectrum.png",
        "summary.json",
    ]
    assert "timeseries.csv" not in result.output


def test_a_spectrum_only_scenario_is_an_analysis():
    base = {"acceleration": {"type": "table", "time": [0, 0.01, 0.02], "values": [0, 1, 0]}}
    s = scenario_from_data(
        {
            "system": {"mass": 1.0, "stiffness": 1.0},
            "base": base,
            "spectrum": {"periods": {"start": 0.1, "stop": 1.0, "points": 3}},
        }
    )
    rs = spectrum(s)
    assert rs.sd.shape == (1, 3)  # default damping ratio 0.05
    assert rs.damping_ratios.tolist() == [0.05]


SPEC = {"periods": {"start": 0.1, "stop": 1.0, "points": 5}}


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"spectrum": SPEC}, r"\[spectrum\] needs a ground acceleration record"),
        (
            {
                "spectrum": SPEC,
                "base": {"acceleration": {"type": "harmonic", "amplitude": 1, "frequency": 1}},
            },
            r"\[spectrum\] needs a ground acceleration record",
        ),
        (
            {"spectrum": {"periods": {"start": 0.0, "stop": 1.0}}},
            r"\[spectrum -> periods -> start\] must be > 0",
        ),
        (
            {"spectrum": {"periods": {"start": 2.0, "stop": 1.0}}},
            r"\[spectrum -> periods -> stop\] \(1 s\) must be greater than start",
        ),
        (
            {"spectrum": {"periods": {"start": 0.1, "stop": 1.0, "points": 20000}}},
            r"\[spectrum -> periods -> points\] must be from 2 to 10,000",
        ),
        (
            {"spectrum": {**SPEC, "damping_ratios": [0.05, 1.0]}},
            r"\[spectrum -> damping_ratios\] must all be >= 0 and < 1",
        ),
    ],
)
def test_bad_spectrum_sections_are_refused(data, message):
    sections = {"system": {"mass": 1.0, "stiffness": 1.0}, **data}
    with pytest.raises(ConfigError, match=message):
        scenario_from_data(sections)

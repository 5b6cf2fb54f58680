"""Every shipped scenario loads, runs every analysis it declares, and writes its files."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from springmass import batch
from springmass.config import load_scenario

CONFIGS = Path(__file__).parent.parent / "configs"


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    return batch.run([CONFIGS], tmp_path_factory.mktemp("configs"), jobs=2)


@pytest.mark.parametrize("path", sorted(CONFIGS.glob("*.yaml")), ids=lambda p: p.stem)
def test_shipped_scenario_writes_its_files(report, path):
    scenario = load_scenario(path)
    (outcome,) = [o for o in report.outcomes if o.name == scenario.name]
    assert outcome.error is None, outcome.error
    names = {p.name for p in outcome.files}
    assert {"summary.json", "modes.csv"} <= names
    if scenario.simulation is not None:
        assert {"timeseries.csv", "displacement.png", "phase_portrait.png", "energy.png"} <= names
    if scenario.sweep is not None:
        assert {"sweep.csv", "sweep_amplitude.png", "sweep_phase.png"} <= names
    if scenario.study is not None:
        assert any(n.startswith("study_") and n.endswith(".png") for n in names)
    for file in outcome.files:
        data = file.read_bytes()
        assert data, file
        if file.suffix == ".png":
            assert data[:8] == b"\x89PNG\r\n\x1a\n"
    summary = json.loads((report.out / scenario.name / "summary.json").read_text())
    assert summary["name"] == scenario.name and summary["title"] == scenario.title
    assert summary["natural_frequencies"] == sorted(summary["natural_frequencies"])


def test_shipped_runs_carry_no_warnings(report):
    # the shipped scenarios are examples to copy: none should need a warning
    assert {o.name: o.warnings for o in report.outcomes if o.warnings} == {}


def test_every_file_written_is_one_stale_removal_knows(report):
    """runner.ANALYSIS_FILES lists what may be removed as stale: every file an analysis
    writes must be in it, or an edited scenario would leave that file behind."""
    from springmass.runner import ANALYSIS_FILES

    known = {name for names in ANALYSIS_FILES.values() for name in names} | {"summary.json"}
    written = {p.name for o in report.outcomes for p in o.files}
    assert written <= known, written - known

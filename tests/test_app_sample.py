"""A sampled study through ``batch``: its files, the same bytes for every ``--jobs`` and
batch size, and no Dask unless asked for."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from springmass.app import batch, sample
from springmass.output.figures.samples import histogram_figure, scatter_figure
from springmass.scenario import load_scenario

CONFIG = Path(__file__).parent.parent / "configs" / "monte-carlo-isolator.yaml"


def _files(folder: Path) -> dict[str, bytes]:
    return {
        p.relative_to(folder).as_posix(): p.read_bytes()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


@pytest.fixture(scope="module")
def local(tmp_path_factory):
    out = tmp_path_factory.mktemp("local")
    report = batch.run([CONFIG], out, jobs=1)
    assert not report.failures
    return out / "monte-carlo-isolator"


def test_a_sampled_study_writes_rows_statistics_and_figures_only(local):
    names = {p.name for p in local.iterdir()}
    assert {
        "study_samples.csv",
        "study_summary.json",
        "study_histograms.png",
        "study_scatter.png",
    } <= names
    assert not names & {"study_sweep.csv", "study_amplitude.png", "study_timeseries.csv"}
    lines = (local / "study_samples.csv").read_text().splitlines()
    assert (
        lines[0] == "member,system.stiffness,system.damping,peak_amplitude_1,resonance_frequency_1"
    )
    assert len(lines) == 2001
    table = np.loadtxt(local / "study_samples.csv", delimiter=",", skiprows=1)
    np.testing.assert_array_equal(table[:, 0], np.arange(1, 2001))
    summary = json.loads((local / "study_summary.json").read_text())
    stats = summary["metrics"]["resonance_frequency"]["dof"][0]
    column = table[:, 4]
    assert stats["count"] == 2000 and summary["seed"] == 1
    np.testing.assert_allclose(stats["mean"], column.mean(), rtol=1e-12)
    np.testing.assert_allclose(stats["std"], column.std(ddof=1), rtol=1e-12)
    np.testing.assert_allclose(
        [stats["p5"], stats["p50"], stats["p95"]], np.percentile(column, [5, 50, 95]), rtol=1e-12
    )
    # the median member: sqrt(median k / m) sqrt(1 - 2 zeta^2), zeta of the mean damping
    zeta = 50.0 / (2 * np.sqrt(40000.0 * 10.0))
    median = np.sqrt(4000.0) * np.sqrt(1 - 2 * zeta**2)
    assert abs(stats["p50"] - median) < 0.01 * median
    assert (
        json.loads((local / "summary.json").read_text())["study"]["statistics"]
        == "study_summary.json"
    )


def test_the_bytes_do_not_depend_on_jobs_or_batch_size(local, tmp_path, monkeypatch):
    monkeypatch.setattr(sample, "BATCH_POINTS", 400 * 300)  # 300 members a batch, not 1,310
    assert sample.batch_size(load_scenario(CONFIG)) == 300
    report = batch.run([CONFIG], tmp_path, jobs=2)
    assert not report.failures
    assert _files(tmp_path / "monte-carlo-isolator") == _files(local)


def test_figures_have_units_on_their_axes():
    study = sample.run_sample(load_scenario(CONFIG))
    for figure in (histogram_figure(study, "t"), scatter_figure(study, "t")):
        labels = [ax.get_xlabel() + ax.get_ylabel() for ax in figure.axes]
        assert all("[" in label for label in labels if label)
    x = scatter_figure(study, "t").axes[-2].get_xlabel()
    assert x == "system.stiffness [N/m]"


def test_a_plain_batch_does_not_import_dask(tmp_path):
    code = (
        "import sys; from pathlib import Path; from springmass.app import batch; "
        f"r = batch.run([Path({str(CONFIG)!r})], Path({str(tmp_path)!r}), jobs=1); "
        "assert not r.failures; "
        "print(sorted(m for m in sys.modules if m.split('.')[0] in ('dask', 'distributed')))"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "[]"
